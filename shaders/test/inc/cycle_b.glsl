// Part of an include cycle (see test/include_cycle.frag); line 3 closes it.

#include "test/inc/cycle_a.glsl"
