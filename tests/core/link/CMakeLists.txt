spoonbot_add_qtest(NAME tst_robotlink SOURCES tst_robotlink.cpp simbench.h LIBS spoonbot_link)
spoonbot_add_qtest(NAME tst_linkfaults SOURCES tst_linkfaults.cpp faultytransport.cpp faultytransport.h simbench.h
                   LIBS spoonbot_link)
