// The one translation unit that compiles tinygltf's implementation (see engine/gltf_tinygltf.h).
#define TINYGLTF_IMPLEMENTATION
#include "engine/export/gltf_tinygltf.h"
