#pragma once
// The one include for OpenGL in Facet: glad's GL 4.5 core loader.
#include <glad/gl.h>
