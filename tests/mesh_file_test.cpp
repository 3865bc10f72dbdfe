// Meshes from files through assimp: spax's own PLY back, an OBJ from elsewhere (tests/data),
// units, the up axis and placement, and the files spax refuses.
#include <catch2/catch.hpp>

#include "formats/base/atomic_file.hpp"
#include "formats/geometry/mesh_file.hpp"
#include "render/material/builtin_objects.hpp"
#include "spectral/error.hpp"
#include "test_support.hpp"

using namespace spax;

TEST_CASE("a mesh written as spax's PLY reads back through assimp, placed on z = 0 about the axis") {
  test::TempDir dir;
  BuiltinObjectOptions options;
  options.resolution = 48;
  const Object vase = builtin_object("vase", options);
  const TriangleMesh& m = *vase.mesh;
  write_file_atomically(dir / "vase.ply", mesh_ply_bytes(m, "test"));
  const MeshFile back = read_mesh(dir / "vase.ply");
  REQUIRE(back.mesh.faces.size() == m.faces.size());
  REQUIRE(back.mesh.positions.size() <= m.positions.size());  // assimp may join identical vertices
  // The placement moves the box's centre in x and y onto the axis (the handle makes the vase's
  // box off-centre); z already starts at 0. Each face keeps its corners.
  const TriangleMesh::Box box = m.bounds();
  const Eigen::Vector3f shift(static_cast<float>(-0.5 * (box.low.x() + box.high.x())), static_cast<float>(-0.5 * (box.low.y() + box.high.y())), 0.f);
  double worst = 0;
  for (std::size_t f = 0; f < m.faces.size(); f += 97)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, double((back.mesh.positions[back.mesh.faces[f][k]] - (m.positions[m.faces[f][k]] + shift)).norm()));
  CHECK(worst < 1e-4);
  // Normals come from the file (unit, the same as written).
  CHECK((back.mesh.normals[back.mesh.faces[5][0]] - m.normals[m.faces[5][0]]).norm() < 1e-5);
  CHECK(back.region_names.size() == 1);  // PLY has no materials: one region
}

TEST_CASE("an OBJ from elsewhere: units, size, up axis") {
  const std::filesystem::path fish = test::source_path("tests/data/meshes/fish.obj");
  MeshReadOptions sized;
  sized.size_mm = 60, sized.up = 'y';
  const MeshFile a = read_mesh(fish, sized);
  CHECK(a.mesh.faces.size() == 1886);
  const TriangleMesh::Box box = a.mesh.bounds();
  CHECK((box.high - box.low).maxCoeff() == Approx(60).epsilon(1e-6));
  CHECK(box.low.z() == Approx(0).margin(1e-5));
  CHECK(0.5 * (box.low.x() + box.high.x()) == Approx(0).margin(1e-4));
  // +y up becomes +z: the fish's y extent (1.75 units) is now its height.
  CHECK(box.high.z() / (box.high - box.low).maxCoeff() == Approx(1.75 / 2.92).epsilon(0.01));
  MeshReadOptions cm;
  cm.mm_per_unit = 10;  // 2.9 units: 29 mm
  CHECK((read_mesh(fish, cm).mesh.bounds().high - read_mesh(fish, cm).mesh.bounds().low).maxCoeff() == Approx(29.2).epsilon(0.01));
  // In its own units (2.9 mm across) it is refused as absurd, with how to say otherwise.
  CHECK_THROWS_WITH(read_mesh(fish), Catch::Contains("fish.obj: the mesh is 2.9") && Catch::Contains("--mesh-units"));
}

TEST_CASE("files that are not meshes, or broken ones, are refused naming the file and element") {
  test::TempDir dir;
  test::write_text(dir / "a.obj", "not a mesh\n");
  CHECK_THROWS_AS(read_mesh(dir / "a.obj"), InputError);
  test::write_text(dir / "nan.obj", "v 0 0 0\nv 10 0 0\nv nan 10 0\nf 1 2 3\n");
  CHECK_THROWS_WITH(read_mesh(dir / "nan.obj"), Catch::Contains("nan.obj: vertex 2 has a non-finite position"));
  test::write_text(dir / "flat.obj", "v 0 0 0\nv 10 0 0\nv 20 0 0\nv 0 10 0\nf 1 2 4\nf 1 2 3\n");
  CHECK_THROWS_WITH(read_mesh(dir / "flat.obj"), Catch::Contains("flat.obj: face 1") && Catch::Contains("degenerate"));
  CHECK_THROWS_WITH(read_mesh(dir / "missing.ply"), Catch::Contains("no such mesh file"));
}
