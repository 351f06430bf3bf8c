#version 460
#extension GL_GOOGLE_include_directive : require
#define PENUMBRA_CAPTURE_POSITIONS
#include "water_vertex.glsl"
