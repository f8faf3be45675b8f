// tinyobjloader's implementation, compiled here from Debian's header (libtinyobjloader-dev,
// single precision as Debian's library is) instead of linking Debian's libtinyobjloader: its
// number parser multiplies and adds, and GCC contracts that into fused multiply-adds where the
// machine has them (Debian's arm64 library holds 11), which would change the values an .obj
// file gives. Here it is compiled under Glass's float rules (-ffp-contract=off), the same bits
// on every machine; on x86-64 the values are those of Debian's library (which has no FMA).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
