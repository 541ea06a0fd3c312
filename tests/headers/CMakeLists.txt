# Public headers compile on their own (each as the only include of a translation unit); the
# self-check proves the test fails on a header that misses an include.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.sh)
set(dirs ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
add_test(NAME headers.self_contained COMMAND ${check} ${CMAKE_CXX_COMPILER} ${CMAKE_C_COMPILER} ${dirs} --)
add_test(NAME headers.self_check
         COMMAND ${check} ${CMAKE_CXX_COMPILER} ${CMAKE_C_COMPILER} ${dirs} -- ${CMAKE_CURRENT_SOURCE_DIR}/missing_include.hpp)
# Passes only when the checker reports that very header (not on any other failure of the script).
set_tests_properties(headers.self_check PROPERTIES PASS_REGULAR_EXPRESSION "FAIL: [^\n]*missing_include.hpp does not compile on its own")
set_tests_properties(headers.self_contained headers.self_check PROPERTIES TIMEOUT 300)

# Every switch over a curve kind (and the channel table's enums) names every case: no default
# falls through to linear. The evaluation sources that switch over them, checked with -Wswitch-enum.
add_test(NAME headers.switch_enum
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -Wswitch-enum -Werror
                 -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include -I${PROJECT_SOURCE_DIR}/src
                 ${PROJECT_SOURCE_DIR}/src/eval/clip_plan.cpp ${PROJECT_SOURCE_DIR}/src/eval/clip_pose.cpp
                 ${PROJECT_SOURCE_DIR}/src/eval/node_channels.cpp ${PROJECT_SOURCE_DIR}/src/eval/curves.cpp)
set_tests_properties(headers.switch_enum PROPERTIES TIMEOUT 300)
