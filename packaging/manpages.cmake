# Man pages of spoonbot and spoonbot-cli, generated at build time from their --help (help2man).
find_program(HELP2MAN_EXECUTABLE help2man REQUIRED)
set(spoonbot_manpages)
function(spoonbot_add_manpage target name)
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${target}.1.gz)
    add_custom_command(OUTPUT ${page}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/manpage.sh ${page} $<TARGET_FILE:${target}> ${name} ${ARGN}
        DEPENDS ${target} ${CMAKE_CURRENT_SOURCE_DIR}/manpage.sh
        COMMENT "Writing the man page of ${target}"
        VERBATIM)
    install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    set(spoonbot_manpages ${spoonbot_manpages} ${page} PARENT_SCOPE)
endfunction()
spoonbot_add_manpage(spoonbot-cli "plan, run and flash the spoon-feeding robot from the command line" --subcommands)
if(SPOONBOT_BUILD_GUI)
    spoonbot_add_manpage(spoonbot "drive a spoon-feeding robot arm and plan its trajectories")
endif()
add_custom_target(spoonbot-manpages ALL DEPENDS ${spoonbot_manpages})
