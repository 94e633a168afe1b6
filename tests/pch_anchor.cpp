// The one source of the tests' precompiled-header targets (tests/CMakeLists.txt): CMake needs
// a translation unit to build a precompiled header from.
