#pragma once
// The one way render code includes OpenGL: the loader generated at build time by python3-glad
// (gl:core=3.3, no extensions).
#include <glad/gl.h>
