# Kinematics of the T-R-R-R-R arm: DH forward kinematics, the spoon-tip Jacobian and the
# spoon inverse kinematics. Eigen only, no Qt.
add_library(spoonbot_kinematics STATIC
    spoonpose.h spoontarget.h
    fksolverdh.cpp fksolverdh.h
    jacobiansolverdh.cpp jacobiansolverdh.h
    planarchain.cpp planarchain.h
    bracketsearch.h
    iksolverspoonsearch.cpp iksolverspoonsearchplane.cpp iksolverspoonsearch.h
)
add_library(spoonbot::kinematics ALIAS spoonbot_kinematics)
target_link_libraries(spoonbot_kinematics PUBLIC spoonbot_common)
# Plain C++: no moc for this library.
set_target_properties(spoonbot_kinematics PROPERTIES AUTOMOC OFF)
spoonbot_set_warnings(spoonbot_kinematics)
target_link_libraries(spoonbot_core INTERFACE spoonbot_kinematics)
