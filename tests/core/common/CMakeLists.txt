spoonbot_add_qtest(NAME tst_error SOURCES tst_error.cpp LIBS spoonbot_common Qt6::Core)
