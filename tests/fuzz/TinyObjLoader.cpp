// tinyobjloader's implementation (its one header), compiled into the fuzz targets with the
// sanitizers and coverage, instead of Debian's uninstrumented shared library, so that the
// fuzzer sees and steers through its line reader too. Double precision, as app/scene links it.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
