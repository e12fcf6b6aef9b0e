// The OBJ front end from bytes: triangulation, computed normals, UV tangents,
// normalisation into the unit sphere, tilt, and refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/obj_mesh.hpp"
#include "mesh/obj_syntax.hpp"
#include "mesh/scene_mesh.hpp"

namespace m = ibl::mesh;

TEST(ObjMesh, QuadIsTriangulatedWithComputedNormalsAndUvTangents) {
  // A unit quad in the XZ plane, counter-clockwise seen from +Y, u along -Z.
  const m::TriangleMesh mesh = m::parseObj("q.obj",
                                           "v 0 0 0\nv 0 0 -1\nv 1 0 -1\nv 1 0 0\n"
                                           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                           "f 1/1 4/4 3/3 2/2\n");
  ASSERT_EQ(mesh.triangles(), 2u);
  EXPECT_TRUE(mesh.normalsComputed);
  EXPECT_TRUE(mesh.tangentsFromUvs);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(mesh.normals[k].y, 1, 1e-6);
    EXPECT_NEAR(mesh.tangents[k].z, -1, 1e-6) << k;  // vertex 1 -> 2 is u: toward -Z
    EXPECT_EQ(mesh.tangents[k].w, 1);
  }
}

TEST(ObjMesh, ComputedNormalsAreAreaWeightedAcrossSplitVertices) {
  // Two faces meeting at an edge, the shared corner written twice: one of area 1
  // facing +Z, one of area 3 facing +X. The normal at the shared positions is (3, 0, 1)/|.|.
  const m::TriangleMesh mesh = m::parseObj("w.obj",
                                           "v 0 0 0\nv 2 0 0\nv 0 1 0\n"
                                           "v 0 0 0\nv 0 1 0\nv 0 0 -6\n"
                                           "f 1 2 3\nf 4 6 5\n");
  const glm::vec3 expect = glm::normalize(glm::vec3(3, 0, 1));
  // Corner 0 of face 0 is the shared (0, 0, 0).
  EXPECT_NEAR(mesh.normals[0].x, expect.x, 1e-6);
  EXPECT_NEAR(mesh.normals[0].z, expect.z, 1e-6);
  // Corner 1 of face 0, (2, 0, 0), only touches face 0.
  EXPECT_NEAR(mesh.normals[1].z, 1, 1e-6);
  EXPECT_FALSE(mesh.tangentsFromUvs);
  EXPECT_EQ(mesh.tangents[0].w, 0);
}

TEST(ObjMesh, NormalisedIntoTheUnitSphereAndTilted) {
  m::TriangleMesh mesh = m::parseObj("t.obj", "v 10 10 10\nv 14 10 10\nv 10 13 10\nf 1 2 3\n");
  m::normaliseToUnitSphere(mesh);
  // Bounding-box centre (12, 11.5, 10); the farthest vertex at distance 2.5.
  float far = 0;
  for (const auto& p : mesh.positions) far = std::max(far, glm::length(p));
  EXPECT_NEAR(far, 1, 1e-6);
  EXPECT_NEAR(mesh.positions[0].x, -0.8, 1e-6);
  EXPECT_NEAR(mesh.positions[0].y, -0.6, 1e-6);
  m::TriangleMesh plane = m::builtInPlane();
  m::tiltAboutX(plane, 90);  // Rx(90): +Z -> -Y, +Y -> +Z
  EXPECT_NEAR(plane.normals[0].y, -1, 1e-6);
  EXPECT_NEAR(plane.tangents[0].x, 1, 1e-6);
}

TEST(ObjMesh, RefusalsNameTheSource) {
  for (const char* bad : {"", "v 0 0 0\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "v 0 0\nf 1 1 1\n",
                          "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n",
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", "hello\n"}) {
    try {
      m::parseObj("bad.obj", bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const ibl::ToolError& e) {
      EXPECT_EQ(e.file(), "bad.obj") << e.what();
    }
  }
  EXPECT_EQ(m::objSyntaxProblem("# c\n\nv 1 2 3\nvt 0.5 0.5\nvn 0 0 1\nf 1/1/1 1//1 1/1\ng x\n"), "");
  EXPECT_EQ(m::objSyntaxProblem("v 1 2 3\nf 1 2\n"), "line 2: a face needs at least 3 vertices");
}
