// Part of an include cycle (see test/include_cycle.frag).
#include "test/inc/cycle_b.glsl"
