# SPDX-License-Identifier: BSD-3-Clause
# The project's references point into the project: no file cites the research notes the code was
# first written from (only docs/ and the paper's own numbering), and every docs/<page>.md#<anchor>
# cited anywhere names a heading that exists.
add_test(NAME docs_citations
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/citations.cmake)
set_tests_properties(docs_citations PROPERTIES LABELS docs TIMEOUT 60)
# The licence: LICENSE at the root, an SPDX line in every source file.
add_test(NAME source_licence
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/licence.cmake)
set_tests_properties(source_licence PROPERTIES LABELS docs TIMEOUT 60)
