#pragma once
// The one place that includes the OpenGL headers (GLVND's libOpenGL exports the 4.5 core entry
// points, so no loader is needed).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
