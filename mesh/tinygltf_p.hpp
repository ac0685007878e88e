// tinygltf as Sightline configures it: every file that names tinygltf types includes this header,
// so all of them see the same configuration. Private to mesh/.
//
// - No images: TINYGLTF_NO_STB_IMAGE(_WRITE) and TINYGLTF_NO_EXTERNAL_IMAGE, plus a loader callback
//   that ignores the bytes (read_gltf.cpp), so a texture is never decoded or even opened.
// - No file system of its own: TINYGLTF_NO_FS; read_gltf.cpp supplies callbacks that read buffer
//   files with Sightline's size limits and only next to the glTF file.
// - The project's nlohmann-json (Debian's nlohmann-json3-dev), included here, not by tinygltf.
// Debian's libtinygltf.so is not linked: it is built with stb_image and the default file system.
#pragma once

#include <nlohmann/json.hpp>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#define TINYGLTF_NO_INCLUDE_JSON
#include <tiny_gltf.h>
