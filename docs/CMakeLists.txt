# The README's Table VII figure and table, made by the build from spoonbot-cli itself (the
# engineering screen's charts, offscreen), so they show what the program computes today.
# Written under the build directory, never committed.
if(SPOONBOT_BUILD_GUI)
    set(table7_args "compare --profiles parabolic,cubic,quintic,septic,nonic \
--from 90,90,0,0,-101 --to 90,90,0,0,0.5 --duration 6 --joints 5")
    set(table7_png ${CMAKE_CURRENT_BINARY_DIR}/table7.png)
    set(table7_txt ${CMAKE_CURRENT_BINARY_DIR}/table7.txt)
    add_custom_command(
        OUTPUT ${table7_png} ${table7_txt}
        COMMAND sh -c "'$<TARGET_FILE:spoonbot-cli>' ${table7_args} --plot '${table7_png}' > '${table7_txt}'"
        DEPENDS spoonbot-cli
        COMMENT "README figure: spoonbot-cli compare (paper Table VII) --plot docs/table7.png"
        VERBATIM)
    add_custom_target(readme_figures ALL DEPENDS ${table7_png} ${table7_txt})
endif()
