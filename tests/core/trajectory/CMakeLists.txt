spoonbot_add_qtest(NAME tst_profilespec SOURCES tst_profilespec.cpp LIBS spoonbot_trajectory)
spoonbot_add_qtest(NAME tst_paperprofiles SOURCES tst_paperprofiles.cpp LIBS spoonbot_trajectory)
spoonbot_add_qtest(NAME tst_trajectoryplanner SOURCES tst_trajectoryplanner.cpp LIBS spoonbot_trajectory)
spoonbot_add_qtest(NAME tst_trajectorymetrics SOURCES tst_trajectorymetrics.cpp LIBS spoonbot_trajectory)
spoonbot_add_qtest(NAME tst_trajectoryproperties SOURCES tst_trajectoryproperties.cpp LIBS spoonbot_trajectory PROPERTY)
spoonbot_add_qtest(NAME tst_otgplanner SOURCES tst_otgplanner.cpp LIBS spoonbot_trajectory)
spoonbot_add_qtest(NAME tst_otgproperties SOURCES tst_otgproperties.cpp LIBS spoonbot_trajectory PROPERTY)
spoonbot_add_qtest(NAME tst_otgreference SOURCES tst_otgreference.cpp LIBS spoonbot_trajectory)
target_compile_definitions(tst_otgreference PRIVATE
    SPOONBOT_OTG_REFERENCE_CSV="${PROJECT_SOURCE_DIR}/tests/data/ruckig-5dof-durations.csv"
    SPOONBOT_OTG_KNOWN_FAILURES="${PROJECT_SOURCE_DIR}/tests/data/otg-known-failures.txt")
