#pragma once
// tinygltf (libtinygltf-dev) as the engine builds it: without its image codecs (the exports carry no textures). The
// engine writes through tinygltf's stream writer into engine/atomic_file.h; tinygltf's file loaders stay for tests.
// Include this header, never <tiny_gltf.h> directly, so that every translation unit sees the same configuration; the
// implementation is compiled once, in engine/src/gltf_tinygltf.cpp.
#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#ifndef TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#endif
#include <tiny_gltf.h>
