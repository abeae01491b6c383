spoonbot_add_qtest(NAME tst_framecodec SOURCES tst_framecodec.cpp protocoltestutil.h
                   LIBS spoonbot_protocol PROPERTY)
spoonbot_add_qtest(NAME tst_messages SOURCES tst_messages.cpp protocoltestutil.h
                   LIBS spoonbot_protocol PROPERTY)
spoonbot_add_qtest(NAME tst_stopdetector SOURCES tst_stopdetector.cpp protocoltestutil.h
                   LIBS spoonbot_protocol PROPERTY)
