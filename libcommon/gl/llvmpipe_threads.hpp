#pragma once
// How llvmpipe spreads a draw over the CPU: the framebuffer is cut into square
// tiles, and each tile of a scene is rasterised by one of its threads. An image
// within one tile therefore runs on one thread however many cores there are.

namespace ibl::gl {

inline constexpr int kLlvmpipeTileSize = 64;  // pixels per side (Mesa's TILE_SIZE)

// The threads llvmpipe rasterises with: LP_NUM_THREADS when set (0 counts as one:
// rasterisation on the calling thread), else the CPUs this process may run on; at
// most 16 (Mesa 22's LP_MAX_THREADS).
int llvmpipeThreads();

}  // namespace ibl::gl
