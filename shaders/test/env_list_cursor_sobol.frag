#version 410 core
#define IBL_SAMPLER_SOBOL 1
#include "test/inc/env_list_cursor_body.glsl"
