spoonbot_add_qtest(NAME tst_fksolverdh SOURCES tst_fksolverdh.cpp
                   LIBS spoonbot_kinematics spoonbot_robot PROPERTY)
spoonbot_add_qtest(NAME tst_iksolverspoonsearch SOURCES tst_iksolverspoonsearch.cpp
                   LIBS spoonbot_kinematics spoonbot_robot PROPERTY)
