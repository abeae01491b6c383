# The README's screenshots as AppStream <screenshots>, for a given web address of
# resources/screenshots/ (AppStream accepts only web addresses); nothing for an empty one.
function(spoonbot_metainfo_screenshots base_url out_var)
    if(base_url STREQUAL "")
        set(${out_var} "" PARENT_SCOPE)
        return()
    endif()
    if(NOT base_url MATCHES "^https://")
        message(FATAL_ERROR "SPOONBOT_SCREENSHOT_BASE_URL is '${base_url}'; it must start with https://")
    endif()
    # file name | caption (the README's words)
    set(shots
        "1-feed.png|The Feed screen"
        "2-teach.png|Teach: jog the arm and save poses"
        "3-engineering.png|Engineering: four profiles compared"
        "4-3d-view.png|The 3D view of the arm"
        "5-settings.png|Settings: port and robot configuration")
    set(xml "  <screenshots>\n")
    set(type default)
    foreach(shot IN LISTS shots)
        string(REPLACE "|" ";" parts "${shot}")
        list(GET parts 0 file)
        list(GET parts 1 caption)
        if(NOT EXISTS ${PROJECT_SOURCE_DIR}/resources/screenshots/${file})
            message(FATAL_ERROR "the AppStream entry lists resources/screenshots/${file}, which does not exist")
        endif()
        string(APPEND xml "    <screenshot type=\"${type}\">\n"
                          "      <caption>${caption}</caption>\n"
                          "      <image>${base_url}/${file}</image>\n"
                          "    </screenshot>\n")
        set(type extra)
    endforeach()
    string(APPEND xml "  </screenshots>\n")
    set(${out_var} "${xml}" PARENT_SCOPE)
endfunction()
