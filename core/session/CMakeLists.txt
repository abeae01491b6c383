# The application's session logic: the current user's profiles on disk and one feeding
# session on the robot link, and the log of its meals. Qt Core, no widgets.
add_library(spoonbot_session STATIC
    appcontext.cpp appcontext.h
    caregiverphase.cpp caregiverphase.h
    feedingsession.cpp feedingsession.h feedingsessionmoves.cpp feedingsessionwait.cpp
    holdjog.cpp holdjog.h
    mealcsv.cpp mealcsv.h
    mealjson.cpp mealjson.h
    meallogfile.cpp meallogfile.h
    meallogwriter.cpp meallogwriter.h
    mealrecord.cpp mealrecord.h
    mealtracker.cpp mealtracker.h
    motion.cpp motion.h
    stopsource.cpp stopsource.h
    profilejson.cpp profilejson.h
    profilestore.cpp profilestore.h
    teachmath.cpp teachmath.h
    telemetryrecorder.cpp telemetryrecorder.h
    userprofile.cpp userprofile.h
)
add_library(spoonbot::session ALIAS spoonbot_session)
target_link_libraries(spoonbot_session PUBLIC spoonbot_storage spoonbot_cycle spoonbot_link spoonbot_sim spoonbot_trajectory Qt6::Core)
spoonbot_set_warnings(spoonbot_session)
target_link_libraries(spoonbot_core INTERFACE spoonbot_session)
