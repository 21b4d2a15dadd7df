// SPDX-License-Identifier: MIT
// The specialization constant IDs of the shader set, defined once: shaders/lighting.glsl declares
// each constant as layout(constant_id = FACET_SC_...), and engine/src/pipeline_key.hpp fills the
// specialization data by the same names. Valid GLSL and C/C++ alike: #defines and comments only.
#ifndef FACET_SPEC_CONSTANTS_H
#define FACET_SPEC_CONSTANTS_H

#define FACET_SC_METHOD 0                  // 0 flat, 1 Gouraud, 2 Phong
#define FACET_SC_LIGHT_COUNT 1             // 0..16: the light loop runs exactly this often
#define FACET_SC_LIGHT_KINDS 2             // 2 bits per light: 0 directional, 1 point, 2 spot
#define FACET_SC_TWO_SIDED 3               // back faces use -N and the back material
#define FACET_SC_SPECULAR 4                // false: no material of the draw has a specular term
#define FACET_SC_FLAT_IN_GEOMETRY_STAGE 5  // flat assembled by flat.geom, not by vertex pulling
#define FACET_SC_LIGHT_ATTENUATED 6        // bit i: light i's attenuation is not (1, 0, 0)
#define FACET_SC_LIGHT_GLTF_FALLOFF 7      // bit i: light i falls off as glTF says
#define FACET_SC_GOURAUD_CLAMP_VERTEX 8    // Gouraud clamps each vertex colour
#define FACET_SC_SURFACE_FEATURES 9        // textured surfaces: textures sampled, alpha mode
#define FACET_SC_COUNT 10                  // the IDs are 0 .. FACET_SC_COUNT - 1

#endif
