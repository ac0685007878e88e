// The one translation unit that compiles tinygltf's implementation (see mesh/tinygltf_p.hpp).
// <fstream> first: with TINYGLTF_NO_FS tinygltf 2.7 skips the include but its (unused) writers
// still name std::ofstream.
#include <fstream>

#define TINYGLTF_IMPLEMENTATION
#include "mesh/tinygltf_p.hpp"
