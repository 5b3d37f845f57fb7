# CMake generated Testfile for 
# Source directory: /work/wt35f
# Build directory: /work/wt35f/build-x86-64-v3
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test([=[dem]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[dem]~[long]" "--order" "decl")
set_tests_properties([=[dem]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[io]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[io]~[long]" "--order" "decl")
set_tests_properties([=[io]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[scenario]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[scenario]~[long]" "--order" "decl")
set_tests_properties([=[scenario]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[rigid]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[rigid]~[long]" "--order" "decl")
set_tests_properties([=[rigid]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[coupling]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[coupling]~[long]" "--order" "decl")
set_tests_properties([=[coupling]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[superquadric]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[superquadric]~[long]" "--order" "decl")
set_tests_properties([=[superquadric]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[stability]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[stability]~[long]" "--order" "decl")
set_tests_properties([=[stability]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[sweep]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[sweep]~[long]" "--order" "decl")
set_tests_properties([=[sweep]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[restart]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[restart]~[long]" "--order" "decl")
set_tests_properties([=[restart]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[cli]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[cli]~[long]" "--order" "decl")
set_tests_properties([=[cli]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[run]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[run]~[long]" "--order" "decl")
set_tests_properties([=[run]=] PROPERTIES  LABELS "default" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;5;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
add_test([=[long]=] "/work/wt35f/build-x86-64-v3/drumroll_tests" "[long]" "--order" "decl")
set_tests_properties([=[long]=] PROPERTIES  LABELS "long" WORKING_DIRECTORY "/work/wt35f/build-x86-64-v3" _BACKTRACE_TRIPLES "/work/wt35f/tests/tests.cmake;8;add_test;/work/wt35f/tests/tests.cmake;0;;/work/wt35f/CMakeLists.txt;107;include;/work/wt35f/CMakeLists.txt;0;")
