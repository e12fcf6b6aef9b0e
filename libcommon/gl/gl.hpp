#pragma once
// The one way to get the OpenGL API: GLEW's header must come before any other
// GL header (it refuses to be included after <GL/gl.h>), so every file that
// calls GL includes this instead of a system header.
#include <GL/glew.h>
