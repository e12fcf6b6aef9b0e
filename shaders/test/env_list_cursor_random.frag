#version 410 core
#include "test/inc/env_list_cursor_body.glsl"
