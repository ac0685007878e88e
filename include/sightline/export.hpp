// SL_API marks what the shared library exports: the public classes and functions of
// include/sightline/. Everything else in libsightline.so is compiled with hidden visibility (and
// third-party code is kept local by a version script), so a program can only link against this
// API, never against an internal layer or a template of a library Sightline happens to use.
#pragma once

#if defined(_WIN32)
#define SL_API
#else
#define SL_API __attribute__((visibility("default")))
#endif
