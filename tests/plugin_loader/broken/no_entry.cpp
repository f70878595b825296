// SPDX-License-Identifier: BSD-3-Clause
// A shared library that is not an nrtrack plugin: no entry symbol.
extern "C" __attribute__((visibility("default"))) int some_other_library_function(void) { return 7; }
