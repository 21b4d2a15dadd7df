// The shading equation of SHADING_MODEL.md, shared by facet.vert (flat, Gouraud) and
// facet.frag (Phong). Every undefined case of the algebra is handled explicitly: lavapipe's
// pow(0, 0) is 0 and normalize(vec3(0)) is NaN, so neither is relied on.

const uint METHOD_FLAT = 0u;
const uint METHOD_GOURAUD = 1u;
const uint METHOD_PHONG = 2u;

const uint LIGHT_DIRECTIONAL = 0u;
const uint LIGHT_POINT = 1u;
const uint LIGHT_SPOT = 2u;

// The variant switches. One pipeline per combination a scene uses (engine/src/pipeline_key.hpp).
layout(constant_id = 0) const uint METHOD = METHOD_PHONG;
layout(constant_id = 1) const uint LIGHT_COUNT = 1u;
// Two bits per light (light i at bits 2i..2i+1): its kind, so that the loop over a scene's
// lights is unrolled with only the code each light needs.
layout(constant_id = 2) const uint LIGHT_KINDS = 1u;
layout(constant_id = 3) const bool TWO_SIDED = false;
// False when no material drawn by this pipeline has a specular term: the specular path is gone.
layout(constant_id = 4) const bool SPECULAR = true;
// Flat only: the triangle is assembled by the geometry stage (flat.geom) instead of being pulled
// by the vertex shader: the faster way on lavapipe (docs/BENCHMARKS.md).
layout(constant_id = 5) const bool FLAT_IN_GEOMETRY_STAGE = false;
// One bit per light: set when its attenuation is not (1, 0, 0), so that a plain light skips the
// distance and the division.
layout(constant_id = 6) const uint LIGHT_ATTENUATED = 0u;
// One bit per light: set when it falls off as glTF's KHR_lights_punctual says (range window,
// smooth cone between inner and outer angle) instead of the lecture's cutoff and exponent.
layout(constant_id = 7) const uint LIGHT_GLTF_FALLOFF = 0u;

const uint MAX_LIGHTS = 16u;
const float ZERO_LENGTH2 = 1e-12;  // |N|^2 and |L + V|^2 below this are treated as zero
const float LIGHT_AT_POINT = 1e-6;  // a point light closer than this gives its ambient term only
const float MIN_DENOMINATOR = 1e-30;

struct MaterialData {
  vec4 ambient;
  vec4 diffuse;
  vec4 specular;
  vec4 emission;
  vec4 params;  // x: shininess
};

struct LightData {
  vec4 position;     // eye space; w = 0 directional
  vec4 ambient;
  vec4 diffuse;
  vec4 specular;
  vec4 attenuation;  // a, b, c
  vec4 spot;         // xyz: unit spot direction (eye space), w: cos(cutoff)
  vec4 spotParams;   // x: exponent; glTF falloff: y cos(inner angle), z range (0: none)
};

layout(std140, set = 0, binding = 0) uniform FrameData {
  mat4 projection;
  vec4 globalAmbient;
  LightData lights[MAX_LIGHTS];
} frame;

struct ObjectData {
  mat4 modelView;
  mat4 normalMatrix;  // inverse transpose of the upper 3x3 of modelView, in a mat4
  MaterialData front;
  MaterialData back;
};

// The drawn object: a dynamic uniform buffer, one aligned slot per object, selected by the
// dynamic offset of each draw. Uniform (not storage) so that lavapipe loads it once per draw
// instead of gathering it per fragment lane.
layout(std140, set = 0, binding = 1) uniform ObjectBlock {
  ObjectData object;
};

// x^e with x^0 = 1 (also for x = 0), a non-positive base giving 0, and the base clamped to 1 so
// that a cosine rounded to 1 + 1 ulp cannot overflow under a large exponent. Written with
// selects, not branches: lavapipe runs 8 fragments in lock-step and a branch costs both paths.
float definedPow(float x, float e) {
  float p = pow(clamp(x, 1e-30, 1.0), e);
  return e == 0.0 ? 1.0 : (x > 0.0 ? p : 0.0);
}

uint lightKind(uint i) { return (LIGHT_KINDS >> (2u * i)) & 3u; }
bool lightAttenuated(uint i) { return ((LIGHT_ATTENUATED >> i) & 1u) != 0u; }
bool lightGltfFalloff(uint i) { return ((LIGHT_GLTF_FALLOFF >> i) & 1u) != 0u; }

// P: eye-space point. rawN: the normal, any length (zero allowed). Returns rgb clamped, a = kd.a.
vec4 shade(vec3 P, vec3 rawN, MaterialData m) {
  vec3 color = m.emission.rgb + m.ambient.rgb * frame.globalAmbient.rgb;

  float n2 = dot(rawN, rawN);
  bool hasNormal = n2 >= ZERO_LENGTH2;
  vec3 N = rawN * inversesqrt(max(n2, ZERO_LENGTH2));
  float p2 = dot(P, P);
  vec3 V = p2 > 0.0 ? -P * inversesqrt(max(p2, 1e-30)) : vec3(0.0, 0.0, 1.0);

  for (uint i = 0u; i < LIGHT_COUNT; ++i) {
    uint kind = lightKind(i);
    vec3 L;
    float att = 1.0;
    float spot = 1.0;
    bool atPoint = false;
    if (kind == LIGHT_DIRECTIONAL) {
      L = frame.lights[i].position.xyz;  // unit: normalised on the CPU in double precision
    } else {
      vec3 toLight = frame.lights[i].position.xyz - P;
      float d2 = dot(toLight, toLight);
      atPoint = d2 < LIGHT_AT_POINT * LIGHT_AT_POINT;
      float invD = inversesqrt(max(d2, 1e-30));
      L = toLight * invD;
      if (lightAttenuated(i)) {
        float d = d2 * invD;
        vec3 abc = frame.lights[i].attenuation.xyz;
        att = 1.0 / max(abc.x + d * (abc.y + abc.z * d), MIN_DENOMINATOR);
      }
      if (lightGltfFalloff(i)) {
        float range = frame.lights[i].spotParams.z;
        float r = d2 * invD / max(range, 1e-30);
        att *= range > 0.0 ? clamp(1.0 - (r * r) * (r * r), 0.0, 1.0) : 1.0;
      }
      if (kind == LIGHT_SPOT) {
        float c = dot(-L, frame.lights[i].spot.xyz);
        if (lightGltfFalloff(i)) {
          float cosOuter = frame.lights[i].spot.w;
          float width = max(frame.lights[i].spotParams.y - cosOuter, 0.001);
          float t = clamp((c - cosOuter) / width, 0.0, 1.0);
          spot = t * t;
        } else {
          spot = c >= frame.lights[i].spot.w ? definedPow(c, frame.lights[i].spotParams.x) : 0.0;
        }
      }
    }

    vec3 ambient = m.ambient.rgb * frame.lights[i].ambient.rgb;
    float ln = dot(L, N);
    vec3 term = ambient + (hasNormal ? max(ln, 0.0) : 0.0) * m.diffuse.rgb *
                              frame.lights[i].diffuse.rgb;
    if (SPECULAR) {
      vec3 h = L + V;
      float h2 = dot(h, h);
      float nh = dot(N, h * inversesqrt(max(h2, ZERO_LENGTH2)));
      float highlight = definedPow(nh, m.params.x);
      bool lit = hasNormal && ln > 0.0 && h2 >= ZERO_LENGTH2;
      term += (lit ? highlight : 0.0) * m.specular.rgb * frame.lights[i].specular.rgb;
    }
    // A light at the point (L undefined) gives its ambient term only, unattenuated.
    color += atPoint ? ambient : att * spot * term;
  }
  return vec4(clamp(color, 0.0, 1.0), m.diffuse.a);
}
