# Warnings apply to our own targets only (never to Qt or Eigen headers).
function(spoonbot_set_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
