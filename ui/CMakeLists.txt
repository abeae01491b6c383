# spoonbot_ui: the widgets of the application. Logic lives in core (spoonbot_session and
# below); these files stay thin. UI-2 and UI-3 add their files in their marked blocks.
set(spoonbot_ui_shell_sources
    escapestop.cpp escapestop.h
    mainwindow.cpp mainwindow.h
    messageline.cpp messageline.h
    plainwords.cpp plainwords.h
    stopbar.cpp stopbar.h
    stopguard.cpp stopguard.h
    caregiver/caregiverscreen.cpp caregiver/caregiverscreen.h
    caregiver/mealpanel.cpp caregiver/mealpanel.h
    caregiver/switchinput.cpp caregiver/switchinput.h
    teach/jogpanel.cpp teach/jogpanel.h
    teach/profilebar.cpp teach/profilebar.h
    teach/teachscreen.cpp teach/teachscreen.h
    settings/modeltable.cpp settings/modeltable.h
    settings/settingsscreen.cpp settings/settingsscreen.h
)

# engineering screen (UI-2): one line per file
set(spoonbot_ui_engineering_sources
    engineering/boundaryeditor.cpp engineering/boundaryeditor.h
    engineering/compareinputspanel.cpp engineering/compareinputspanel.h
    engineering/engineeringscreen.cpp engineering/engineeringscreen.h
    engineering/exportname.cpp engineering/exportname.h
    engineering/jointvectoreditor.cpp engineering/jointvectoreditor.h
    engineering/measuredview.cpp engineering/measuredview.h
    engineering/metricstable.cpp engineering/metricstable.h
    engineering/profilepicker.cpp engineering/profilepicker.h
)

# 3D view (UI-3): one line per file
set(spoonbot_ui_view3d_sources
    view3d/armscene.cpp view3d/armscene.h
    view3d/armview3d.cpp view3d/armview3d.h
    view3d/armviewport.cpp view3d/armviewport.h
    view3d/orbitcamera.cpp view3d/orbitcamera.h
    view3d/playbackbar.cpp view3d/playbackbar.h
    view3d/playbackclock.cpp view3d/playbackclock.h
    view3d/scenerenderer.cpp view3d/scenerenderer.h
)

# The engineering screen's charts and their pictures: also spoonbot-cli's --plot.
add_library(spoonbot_charts STATIC
    engineering/chartexport.cpp engineering/chartexport.h
    engineering/curvecharts.cpp engineering/curvecharts.h
)
add_library(spoonbot::charts ALIAS spoonbot_charts)
target_include_directories(spoonbot_charts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spoonbot_charts PUBLIC spoonbot::core Qt6::Widgets Qt6::Charts Qt6::Svg)
spoonbot_set_warnings(spoonbot_charts)

add_library(spoonbot_ui STATIC
    ${spoonbot_ui_shell_sources}
    ${spoonbot_ui_engineering_sources}
    ${spoonbot_ui_view3d_sources}
)
add_library(spoonbot::ui ALIAS spoonbot_ui)
target_include_directories(spoonbot_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spoonbot_ui PUBLIC spoonbot::charts spoonbot::core Qt6::Widgets Qt6::Charts Qt6::Svg)
spoonbot_set_warnings(spoonbot_ui)
