spoonbot_add_qtest(NAME tst_jointplan SOURCES tst_jointplan.cpp LIBS spoonbot_cycle spoonbot_robot)
spoonbot_add_qtest(NAME tst_viaplanner SOURCES tst_viaplanner.cpp LIBS spoonbot_cycle spoonbot_robot PROPERTY)
spoonbot_add_qtest(NAME tst_planlimits SOURCES tst_planlimits.cpp LIBS spoonbot_cycle spoonbot_robot)
spoonbot_add_qtest(NAME tst_cartesianline SOURCES tst_cartesianline.cpp LIBS spoonbot_cycle spoonbot_robot)
spoonbot_add_qtest(NAME tst_feedingcycle SOURCES tst_feedingcycle.cpp cycletestsupport.h LIBS spoonbot_cycle spoonbot_robot)
target_compile_definitions(tst_feedingcycle PRIVATE SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spoonbot_add_qtest(NAME tst_feedingcycleparts SOURCES tst_feedingcycleparts.cpp cycletestsupport.h
                   LIBS spoonbot_cycle spoonbot_robot)
target_compile_definitions(tst_feedingcycleparts PRIVATE SPOONBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
