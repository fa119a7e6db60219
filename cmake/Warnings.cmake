# One warning set for every target (libraries, CLI, viewer, bindings, tests):
# cm_target_warnings(<target>). CM_WERROR=ON (make passes it when CI=true) adds -Werror.
set(CM_WARNING_FLAGS -Wall -Wextra -Wshadow)
if(CM_WERROR)
  list(APPEND CM_WARNING_FLAGS -Werror)
endif()
function(cm_target_warnings target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${CM_WARNING_FLAGS}>)
endfunction()
