#pragma once
// Core GL 3.3 entry points straight from the linked library (glvnd's libGL in the viewer,
// libOSMesa in the GL tests): no loader is needed on Linux (deps.md "CMake names").
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
