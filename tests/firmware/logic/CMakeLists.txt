spoonbot_add_qtest(NAME tst_controller SOURCES tst_controller.cpp controllerfixture.h fakeplatform.h
                   LIBS spoonbot_firmware_logic PROPERTY)
spoonbot_add_qtest(NAME tst_controllersafety SOURCES tst_controllersafety.cpp controllerfixture.h fakeplatform.h
                   LIBS spoonbot_firmware_logic PROPERTY)
spoonbot_add_qtest(NAME tst_logicmodules SOURCES tst_logicmodules.cpp fakeplatform.h
                   LIBS spoonbot_firmware_logic PROPERTY)
spoonbot_add_qtest(NAME tst_controllerprotocol SOURCES tst_controllerprotocol.cpp controllerfixture.h fakeplatform.h
                   LIBS spoonbot_firmware_logic)
spoonbot_add_qtest(NAME tst_controllerhold SOURCES tst_controllerhold.cpp controllerfixture.h fakeplatform.h
                   LIBS spoonbot_firmware_logic)
