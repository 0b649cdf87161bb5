#include "core/build_info.h"

// weak: the lagea binary's generated definition replaces it
__attribute__((weak)) const char* lagea::build_commit() { return "unknown"; }
