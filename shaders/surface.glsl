// Textured surfaces: glTF's metallic-roughness material evaluated per fragment, the rule of
// docs/SHADING_MODEL.md, "Textured surfaces". Included after lighting.glsl by the modules built
// with FACET_SURFACE = 1 (shaders/CMakeLists.txt); lecture materials never reach this file, so
// their code and its arithmetic are exactly as before.
//
// The lighting here is written out again rather than shared with shadeUnclamped(): the lecture
// scenes are compared bit for bit across variants, and moving their arithmetic into a shared
// function lets the compiler contract it differently. The two loops must agree on every rule.
//
// Varyings of the surface interface (the same locations in every stage that has them):
//   Phong:          0 eye position, 1 eye normal
//   Gouraud, Flat:  0 D front, 1 S front, 2 D back, 3 S back (flat for Flat)
//   all:            4 uv of base colour (xy) and metallic-roughness (zw), 5 uv of normal (xy) and
//                   occlusion (zw), 6 uv of emissive (xy), 7 COLOR_0, 8 eye tangent (Phong),
//                   9.. the material's factors (flat; surfaceFactor[3]), then Phong's packed data
// The uv of each texture is its TEXCOORD set through its transform, computed per vertex: the
// transform is affine, so it commutes with the interpolation.

const uint SURFACE_BASE_COLOR = 1u;
const uint SURFACE_METALLIC_ROUGHNESS = 2u;
const uint SURFACE_NORMAL = 4u;
const uint SURFACE_OCCLUSION = 8u;
const uint SURFACE_EMISSIVE = 16u;
const uint SURFACE_MASK = 32u;   // alphaMode MASK: discard below the cut-off
const uint SURFACE_BLEND = 64u;  // alphaMode BLEND: alpha from the surface

bool surfaceHas(uint feature) {
  return (SURFACE_FEATURES & feature) != 0u;
}

// docs/GLTF.md: Beckmann's peak curvature, alpha = r^2, shininess = 2 / alpha^2 - 2, capped.
const float GLTF_MAX_SHININESS = 8192.0;
float shininessFromRoughness(float roughness) {
  float alpha = clamp(roughness, 0.0, 1.0);
  alpha *= alpha;
  float alpha2 = alpha * alpha;
  return alpha2 <= 2.0 / (GLTF_MAX_SHININESS + 2.0) ? GLTF_MAX_SHININESS
                                                    : max(2.0 / alpha2 - 2.0, 0.0);
}

// docs/GLTF.md, "Materials": the ambient light the specular lobe reflects, E_spec(N.V, r, k_s),
// a fit to the GGX lobe's directional albedo; mu = max(N.V, 0) with the unit normal.
vec3 ambientSpecular(vec3 ks, float roughness, float mu) {
  float r = clamp(roughness, 0.0, 1.0);
  float m = clamp(mu, 0.0, 1.0);
  float lobe = 1.0 - 0.72 * definedPow(r, 2.3) * definedPow(m, 0.31);
  float rim = definedPow(1.0 - m, 5.0) * definedPow(1.0 - r, 1.5);
  return ks * lobe + (vec3(1.0) - ks) * rim;
}
// The highlight's normalisation: (beta + 2) / 8 is the GGX lobe's peak for every roughness.
float specularNormalisation(float shininess) { return (shininess + 2.0) / 8.0; }

#if defined(FACET_FRAGMENT_STAGE)
layout(set = 2, binding = 0) uniform sampler2D baseColorTexture;
layout(set = 2, binding = 1) uniform sampler2D metallicRoughnessTexture;
layout(set = 2, binding = 2) uniform sampler2D normalTexture;
layout(set = 2, binding = 3) uniform sampler2D occlusionTexture;
layout(set = 2, binding = 4) uniform sampler2D emissiveTexture;
#endif

#if !defined(FACET_FRAGMENT_STAGE) && !defined(FACET_GEOMETRY_STAGE)
// Texture k's coordinates at this vertex.
vec2 surfaceUv(uint k, vec4 texcoords) {
  vec4 row0 = object.uvTransform[2u * k];
  vec4 row1 = object.uvTransform[2u * k + 1u];
  vec2 uv = row0.w > 0.5 ? texcoords.zw : texcoords.xy;
  return vec2(dot(row0.xyz, vec3(uv, 1.0)), dot(row1.xyz, vec3(uv, 1.0)));
}
#endif

// Light i seen from P, shared by shadeSplit and shadeSurface: the direction L, the factor
// att * spot, and whether the light sits at the point (its ambient term only). The same rules as
// shadeUnclamped's loop in lighting.glsl, which keeps its own copy (see the top of this file).
void lightAt(uint i, vec3 P, out vec3 L, out float factor, out bool atPoint) {
  uint kind = lightKind(i);
  float att = 1.0;
  float spot = 1.0;
  atPoint = false;
  if (kind == LIGHT_DIRECTIONAL) {
    L = lightPosition(i);
  } else {
    vec3 toLight = lightPosition(i) - P;
    float d2 = dot(toLight, toLight);
    atPoint = d2 < LIGHT_AT_POINT * LIGHT_AT_POINT;
    float invD = inversesqrt(max(d2, 1e-30));
    L = toLight * invD;
    if (lightAttenuated(i)) {
      float d = d2 * invD;
      vec3 abc = lightAttenuation(i);
      att = 1.0 / max(abc.x + d * (abc.y + abc.z * d), MIN_DENOMINATOR);
    }
    if (lightGltfFalloff(i)) {
      float range = lightRange(i);
      float r = d2 * invD / max(range, 1e-30);
      att *= range > 0.0 ? clamp(1.0 - (r * r) * (r * r), 0.0, 1.0) : 1.0;
    }
    if (kind == LIGHT_SPOT) {
      float c = dot(-L, lightSpotDirection(i));
      if (lightGltfFalloff(i)) {
        float cosOuter = lightCosCutoff(i);
        float width = max(lightCosInner(i) - cosOuter, 0.001);
        float t = clamp((c - cosOuter) / width, 0.0, 1.0);
        spot = t * t;
      } else {
        spot = c >= lightCosCutoff(i) ? definedPow(c, lightSpotExponent(i)) : 0.0;
      }
    }
  }
  factor = att * spot;
}

#if !defined(FACET_FRAGMENT_STAGE) || FACET_PACKED_SLOTS == 0
// Gouraud's and Flat's lighting, kept in two parts (docs/SHADING_MODEL.md): D, every ambient
// and diffuse term (rgb; a = k_d.a), and S, every specular term. The material is the object
// block's, which the CPU fills with the factors' values and no emission for surface draws.
void shadeSplit(vec3 P, vec3 rawN, bool back, out vec4 D, out vec3 S) {
  float n2 = dot(rawN, rawN);
  bool hasNormal = n2 >= ZERO_LENGTH2;
  vec3 N = rawN * inversesqrt(max(n2, ZERO_LENGTH2));
  float p2 = dot(P, P);
  vec3 V = p2 > 0.0 ? -P * inversesqrt(max(p2, 1e-30)) : vec3(0.0, 0.0, 1.0);

  // The glTF lobe (docs/GLTF.md): k_a + E_spec in every ambient term, the highlight normalised.
  // E_spec, the ambient the specular lobe reflects, is specular: it goes into S.
  vec3 ks = materialSpecular(back).rgb;
  float mu = hasNormal ? clamp(dot(N, V), 0.0, 1.0) : 0.0;
  vec3 ka = materialAmbient(back).rgb;
  vec3 lobeAmbient = ambientSpecular(ks, object.surface[2].y, mu);
  float norm = specularNormalisation(shininess(0u, back));
  vec3 ambientSum = frame.globalAmbient.rgb;
  for (uint i = 0u; i < LIGHT_COUNT; ++i)
    if (lightPlain(i)) ambientSum += frame.lights[i].ambient.rgb;
  vec3 d = ka * ambientSum;
  vec3 s = lobeAmbient * ambientSum;

  for (uint i = 0u; i < LIGHT_COUNT; ++i) {
    vec3 L;
    float factor;
    bool atPoint;
    lightAt(i, P, L, factor, atPoint);
    vec3 lightAmbient = lightPlain(i) ? vec3(0.0) : frame.lights[i].ambient.rgb;
    vec3 ambient = ka * lightAmbient;
    float ln = dot(L, N);
    vec3 diffuseTerm = ambient + (hasNormal ? max(ln, 0.0) : 0.0) * diffuseProduct(i, back);
    vec3 h = L + V;
    float h2 = dot(h, h);
    float nh = dot(N, h * inversesqrt(max(h2, ZERO_LENGTH2)));
    float highlight = definedPow(nh, shininess(i, back));
    bool lit = hasNormal && ln > 0.0 && h2 >= ZERO_LENGTH2;
    vec3 specularTerm = (lit ? highlight * norm : 0.0) * specularProduct(i, back);
    d += atPoint ? ambient : factor * diffuseTerm;
    s += atPoint ? lobeAmbient * lightAmbient
                 : factor * (specularTerm + lobeAmbient * lightAmbient);
  }
  D = vec4(clamp(d, 0.0, MAX_UNCLAMPED), materialAlpha(back));
  S = clamp(s, 0.0, MAX_UNCLAMPED);
  if (GOURAUD_CLAMP_VERTEX) {
    D.rgb = clamp(D.rgb, 0.0, 1.0);
    S = clamp(S, 0.0, 1.0);
  }
}
#endif

#if defined(FACET_FRAGMENT_STAGE)
// The material at this fragment (Phong's per-fragment rule).
struct SurfacePoint {
  vec3 ka;  // before the glTF lobe's ambient and the occlusion
  float occlusion;
  float roughness;
  vec3 kd;
  vec3 ks;
  vec3 ke;
  float shininess;
  float alpha;  // before the alpha mode is applied
};

// The equation with the fragment's material. The light data are the packed slots (or the
// blocks) of a unit material, so diffuseProduct(i) is I_d, constantTerm the ambient sum.
vec4 shadeSurface(vec3 P, vec3 rawN, bool back, SurfacePoint m) {
  float n2 = dot(rawN, rawN);
  bool hasNormal = n2 >= ZERO_LENGTH2;
  vec3 N = rawN * inversesqrt(max(n2, ZERO_LENGTH2));
  float p2 = dot(P, P);
  vec3 V = p2 > 0.0 ? -P * inversesqrt(max(p2, 1e-30)) : vec3(0.0, 0.0, 1.0);

  // The glTF lobe (docs/GLTF.md): k_a + E_spec in every ambient term, the highlight normalised.
  float mu = hasNormal ? clamp(dot(N, V), 0.0, 1.0) : 0.0;
  vec3 ka = (m.ka + ambientSpecular(m.ks, m.roughness, mu)) * m.occlusion;
  vec3 ks = m.ks * specularNormalisation(m.shininess);
  vec3 color = m.ke + ka * constantTerm(back);

  for (uint i = 0u; i < LIGHT_COUNT; ++i) {
    vec3 L;
    float factor;
    bool atPoint;
    lightAt(i, P, L, factor, atPoint);
    vec3 ambient = lightPlain(i) ? vec3(0.0) : ka * ambientProduct(i, back);
    float ln = dot(L, N);
    vec3 term = ambient + (hasNormal ? max(ln, 0.0) : 0.0) * m.kd * diffuseProduct(i, back);
    vec3 h = L + V;
    float h2 = dot(h, h);
    float nh = dot(N, h * inversesqrt(max(h2, ZERO_LENGTH2)));
    float highlight = definedPow(nh, m.shininess);
    bool lit = hasNormal && ln > 0.0 && h2 >= ZERO_LENGTH2;
    term += (lit ? highlight : 0.0) * ks * specularProduct(i, back);
    color += atPoint ? ambient : factor * term;
  }
  return vec4(clamp(color, 0.0, MAX_UNCLAMPED), m.alpha);
}

// The normal map's normal (docs/SHADING_MODEL.md): N_g normalised, T made orthogonal to it,
// B = w cross(N_g, T); N_g itself where there is no usable frame.
vec3 perturbedNormal(vec3 geometric, vec4 tangent, vec3 sampled, float scale) {
  float g2 = dot(geometric, geometric);
  if (g2 < ZERO_LENGTH2) return geometric;
  vec3 Ng = geometric * inversesqrt(g2);
  vec3 t = tangent.xyz - Ng * dot(Ng, tangent.xyz);
  float t2 = dot(t, t);
  if (t2 < ZERO_LENGTH2) return Ng;
  vec3 T = t * inversesqrt(t2);
  vec3 B = (tangent.w < 0.0 ? -1.0 : 1.0) * cross(Ng, T);
  vec3 n = (2.0 * sampled - 1.0) * vec3(scale, scale, 1.0);
  return T * n.x + B * n.y + Ng * n.z;
}

// MASK discards below the cut-off and is opaque above it; OPAQUE is opaque.
float surfaceAlpha(float alpha, float cutoff) {
  if (surfaceHas(SURFACE_MASK) && alpha < cutoff) discard;
  return surfaceHas(SURFACE_BLEND) ? alpha : 1.0;
}
#endif
