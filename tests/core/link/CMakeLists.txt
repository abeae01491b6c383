spoonbot_add_qtest(NAME tst_robotlink SOURCES tst_robotlink.cpp simbench.h LIBS spoonbot_sim)
spoonbot_add_qtest(NAME tst_motiongate SOURCES tst_motiongate.cpp LIBS spoonbot_link)
spoonbot_add_qtest(NAME tst_framechannel SOURCES tst_framechannel.cpp LIBS spoonbot_link)
spoonbot_add_qtest(NAME tst_planvalidation SOURCES tst_planvalidation.cpp LIBS spoonbot_link)
spoonbot_add_qtest(NAME tst_linkfaults SOURCES tst_linkfaults.cpp faultytransport.cpp faultytransport.h simbench.h
                   LIBS spoonbot_sim)
# Minutes of emulated motion (seconds of wall time): opt-in, `ctest -L soak`.
spoonbot_add_qtest(NAME tst_linksoak SOURCES tst_linksoak.cpp simbench.h LIBS spoonbot_sim LABELS soak)
spoonbot_add_qtest(NAME tst_linkstopbutton SOURCES tst_linkstopbutton.cpp simbench.h LIBS spoonbot_sim)
