# SPDX-License-Identifier: BSD-3-Clause
# An out-of-tree plugin built against the installed headers and CMake package.
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${PROJECT_BINARY_DIR}/out_of_tree_work
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/point_mass -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.cmake)
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 300)
