// Triangle meshes and the procedural shapes Facet ships. A Mesh is plain CPU data; the renderer
// uploads it once and keys its GPU copy on the Mesh's address, so share meshes by shared_ptr.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace facet {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // one per position; may be empty before computeVertexNormals
  std::vector<std::uint32_t> indices;  // triangle list, counter-clockwise seen from the front
  // Surface attributes of glTF meshes; each is empty or holds one entry per position.
  std::vector<glm::vec2> texcoords0;  // TEXCOORD_0 (glTF's u right, v down the image)
  std::vector<glm::vec2> texcoords1;  // TEXCOORD_1
  std::vector<glm::vec4> colors;      // COLOR_0, linear RGBA in [0, 1] (VEC3 gets a = 1)
  // TANGENT: xyz a unit tangent along +u, w = +-1 the handedness: bitangent = w cross(N, T).
  std::vector<glm::vec4> tangents;

  bool hasSurfaceAttributes() const {
    return !texcoords0.empty() || !texcoords1.empty() || !colors.empty() || !tangents.empty();
  }

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// How vertex normals are formed from the faces around a vertex. The lecture's rule is the plain
// sum of unit face normals (Unweighted); the others are offered by name.
enum class NormalWeighting {
  Unweighted,  // n = normalize(sum of unit face normals) -- the lecture's rule
  Area,        // n = normalize(sum of unnormalised cross products) -- weights by twice the area
  Angle,       // n = normalize(sum of unit face normals * corner angle)
};

// Replaces mesh.normals with normals averaged from the faces sharing each vertex (vertices are
// shared by index only; a seam with duplicated positions keeps its crease). Degenerate
// triangles contribute nothing; a vertex with no non-degenerate face gets a zero normal.
void computeVertexNormals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::Unweighted);

// Fills mesh.tangents for normal maps by MikkTSpace's rules (docs/GLTF.md, "Tangents"), from
// the positions, normals, indices and the texture coordinates of set `texCoordSet` (0: texcoords0,
// 1: texcoords1): per triangle the direction of +u, summed over the triangles around a vertex by
// corner angle, made orthogonal to the vertex normal; w = +-1 so that w cross(N, T) points to
// the image's top (-v). A vertex whose triangles disagree on w (mirrored coordinates) is split:
// its w = -1 corners get a copy of it (every attribute copied), so positions may grow. Where the
// coordinates give no direction (degenerate), T is a unit vector perpendicular to N. Throws
// InputError when the normals or the coordinates are not one per position.
void generateTangents(Mesh& mesh, int texCoordSet = 0);

// True when the mesh, its positions welded by value, is closed and consistently wound with its
// front faces outward (positive signed volume): every directed edge of a triangle with three
// distinct welded corners appears exactly once, and its reverse exactly once. From any point
// outside such a mesh, every back face lies behind a front face.
bool isClosedOutward(const Mesh& mesh);

// UV sphere of the given radius at the origin, poles on +-Y, `segments` around and `rings` from
// pole to pole; (segments + 1) * (rings + 1) vertices, normal = position / radius. This is the
// "lecture sphere" layout of the peer benchmark.
Mesh makeUvSphere(int segments, int rings, float radius = 1.0f);
// Square in the XZ plane, centred at the origin, normal +Y, `divisions` quads per side.
Mesh makePlane(float size = 2.0f, int divisions = 1);
// Axis-aligned cube of the given edge length at the origin, 24 vertices, face normals.
Mesh makeCube(float size = 2.0f);
// Torus around +Y: `majorRadius` to the tube centre, `minorRadius` of the tube.
Mesh makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments);

// Bicubic Bezier patches (16 control points each, row-major) as in the classic teapot data set.
struct BezierPatchSet {
  std::vector<std::array<glm::dvec3, 16>> patches;
};
// Parses the ".bpt" text format (patch count; per patch "3 3" then 16 "x y z" lines). Throws
// InputError naming `source` and the line on malformed input.
BezierPatchSet parseBezierPatches(const std::string& text, const std::string& source);
// The Utah teapot shipped with Facet (embedded; no file needed at run time).
const BezierPatchSet& utahTeapotPatches();
// Tessellates every patch into level x level quads; positions from the patch, normals from the
// analytic derivatives (with the limit taken at degenerate corners). Converts the teapot's
// Z-up data to Facet's Y-up world when `zUpToYUp` is set.
Mesh tessellateBezierPatches(const BezierPatchSet& patches, int level, bool zUpToYUp = true);

}  // namespace facet
