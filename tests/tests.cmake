# ctest entries by Catch2 tag. `ctest -L default` is the suite README.md runs (minutes on 2 cores);
# `ctest -L long` holds the slow regression and stability runs.
set(DRUMROLL_TEST_GROUPS app dem io scenario rigid coupling superquadric stability sweep restart cli run)
foreach(group ${DRUMROLL_TEST_GROUPS})
  add_test(NAME ${group} COMMAND drumroll_tests "[${group}]~[long]" --order decl)
  set_tests_properties(${group} PROPERTIES LABELS default WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
add_test(NAME long COMMAND drumroll_tests "[long]" --order decl)
set_tests_properties(long PROPERTIES LABELS long WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
