# Passes only when SOURCE fails to compile AND the compiler's output matches EXPECT (a regular
# expression): a file that must not compile, refused for the reason it is there for. (WILL_FAIL
# alone would also pass on a typo or a missing include.)
# Usage: cmake -DCXX=<compiler> -DSOURCE=<file.cpp> "-DINCLUDES=<dir;dir>" "-DEXPECT=<regex>"
#        -P expect_compile_error.cmake
foreach(var CXX SOURCE INCLUDES EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "expect_compile_error: -D${var}=... is missing")
  endif()
endforeach()
set(flags -std=c++20 -fsyntax-only)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${flags} ${SOURCE} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but it must be refused")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "${SOURCE} was refused, but the diagnostic does not match '${EXPECT}':\n"
                      "${out}${err}")
endif()
message(STATUS "${SOURCE}: refused as expected (matches '${EXPECT}')")
