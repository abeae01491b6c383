spoonbot_add_qtest(NAME tst_robotlink SOURCES tst_robotlink.cpp simbench.h LIBS spoonbot_link)
