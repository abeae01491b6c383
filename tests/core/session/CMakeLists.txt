spoonbot_add_qtest(NAME tst_profilestore SOURCES tst_profilestore.cpp LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_caregiverphase SOURCES tst_caregiverphase.cpp LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_feedingsession SOURCES tst_feedingsession.cpp sessionposes.h
                   ../link/simbench.h LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_telemetryrecorder SOURCES tst_telemetryrecorder.cpp ../link/simbench.h
                   LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_motionhandle SOURCES tst_motionhandle.cpp ../link/simbench.h LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_meallogfile SOURCES tst_meallogfile.cpp LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_mealtracker SOURCES tst_mealtracker.cpp sessionposes.h ../link/simbench.h
                   LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_mealcsv SOURCES tst_mealcsv.cpp LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_rest SOURCES tst_rest.cpp sessionposes.h ../link/simbench.h LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_bitetiming SOURCES tst_bitetiming.cpp sessionposes.h ../link/simbench.h LIBS spoonbot_session)
spoonbot_add_qtest(NAME tst_holdjog SOURCES tst_holdjog.cpp sessionposes.h ../link/simbench.h LIBS spoonbot_session)
