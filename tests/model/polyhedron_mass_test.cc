#include "d2k/model/polyhedron_mass.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "d2k/model/polyhedron_mesh.h"
#include "support/test_support.h"

namespace d2k {
namespace {

const std::string kData = std::string(D2K_SOURCE_DIR) + "/tests/data/polyhedra/";

// an axis-aligned box of the given corners, faces counter-clockwise seen from outside
Polyhedron box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double density) {
  Polyhedron p;
  p.density = density;
  for (int z = 0; z < 2; ++z) {
    for (int k = 0; k < 4; ++k) {
      const bool x = k == 1 || k == 2, y = k >= 2;
      p.points.emplace_back(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
    }
  }
  p.faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  p.where = {"box.txt", 3, 1};
  return p;
}

Polyhedron tetrahedron(std::vector<Eigen::Vector3d> points, double density) {
  Polyhedron p;
  p.density = density;
  p.points = std::move(points);
  p.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return p;
}

void expect_matrix_near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol) << "got\n" << a << "\nexpected\n" << b;
}

std::string error_of(const Polyhedron& p) { return test::error_of([&] { mass_properties(p); }); }

TEST(PolyhedronMass, UnitCube) {
  const SolidMass mp = mass_properties(box({0, 0, 0}, {1, 1, 1}, 1));
  EXPECT_NEAR(mp.volume, 1, 1e-15);
  EXPECT_NEAR(mp.mass, 1, 1e-15);
  EXPECT_LE((mp.com - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 1e-15);
  expect_matrix_near(mp.inertia_about_com, Eigen::Matrix3d::Identity() / 6, 1e-15);
}

TEST(PolyhedronMass, BoxMatchesTheSolidBoxFormula) {
  // I_xx = m (b^2 + c^2) / 12 for sides a, b, c = 1, 2, 3
  const double m = 6 * 1000;
  const SolidMass mp = mass_properties(box({0, 0, 0}, {1, 2, 3}, 1000));
  EXPECT_NEAR(mp.volume, 6, 1e-14);
  EXPECT_NEAR(mp.mass, m, 1e-10);
  EXPECT_LE((mp.com - Eigen::Vector3d(0.5, 1, 1.5)).norm(), 1e-14);
  const Eigen::Vector3d diag(m * (4 + 9) / 12, m * (1 + 9) / 12, m * (1 + 4) / 12);
  expect_matrix_near(mp.inertia_about_com, diag.asDiagonal().toDenseMatrix(), 1e-9);
}

TEST(PolyhedronMass, CornerTetrahedronMatchesKnownFormulas) {
  // the tetrahedron (0, e_x, e_y, e_z), density 1: V = 1/6, com = (1/4, 1/4, 1/4), and about the
  // com I_xx = 1/80 and I_xy = +1/480 (the product of inertia -integral of x y is -1/120 about the
  // origin, +V/16 after the shift)
  const SolidMass mp =
      mass_properties(tetrahedron({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1));
  EXPECT_NEAR(mp.volume, 1.0 / 6, 1e-16);
  EXPECT_NEAR(mp.mass, 1.0 / 6, 1e-16);
  EXPECT_LE((mp.com - Eigen::Vector3d::Constant(0.25)).norm(), 1e-16);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Constant(1.0 / 480);
  expected.diagonal().setConstant(1.0 / 80);
  expect_matrix_near(mp.inertia_about_com, expected, 1e-16);
}

TEST(PolyhedronMass, RegularTetrahedronIsIsotropic) {
  // edge a = 2 sqrt(2), V = a^3 / (6 sqrt 2) = 8/3, I = m a^2 / 20 about every com axis
  const SolidMass mp =
      mass_properties(tetrahedron({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, 3));
  EXPECT_NEAR(mp.volume, 8.0 / 3, 1e-14);
  EXPECT_NEAR(mp.mass, 8, 1e-14);
  EXPECT_LE(mp.com.norm(), 1e-15);
  expect_matrix_near(mp.inertia_about_com, 8 * 8.0 / 20 * Eigen::Matrix3d::Identity(), 1e-14);
}

TEST(PolyhedronMass, TranslatedCubeMovesOnlyTheCom) {
  const SolidMass mp = mass_properties(box({10, 20, -5}, {11, 21, -4}, 2));
  EXPECT_NEAR(mp.mass, 2, 1e-13);
  EXPECT_LE((mp.com - Eigen::Vector3d(10.5, 20.5, -4.5)).norm(), 1e-13);
  expect_matrix_near(mp.inertia_about_com, Eigen::Matrix3d::Identity() / 3, 1e-13);
}

TEST(PolyhedronMass, InwardFacesGiveTheSameSolid) {
  Polyhedron p = box({0, 0, 0}, {1, 2, 3}, 1000);
  for (auto& f : p.faces) std::reverse(f.begin(), f.end());
  const SolidMass flipped = mass_properties(p);
  const SolidMass straight = mass_properties(box({0, 0, 0}, {1, 2, 3}, 1000));
  EXPECT_NEAR(flipped.volume, 6, 1e-14);
  EXPECT_NEAR(flipped.mass, straight.mass, 1e-10);
  EXPECT_LE((flipped.com - straight.com).norm(), 1e-14);
  expect_matrix_near(flipped.inertia_about_com, straight.inertia_about_com, 1e-9);
}

TEST(PolyhedronMass, RotatedBoxHasTheRotatedInertia) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Polyhedron p = box({-0.5, -1, -1.5}, {0.5, 1, 1.5}, 1000);
  for (auto& v : p.points) v = r * v + Eigen::Vector3d(4, 5, 6);
  const SolidMass mp = mass_properties(p);
  const Eigen::Vector3d diag(6500, 5000, 2500);
  expect_matrix_near(mp.inertia_about_com, r * diag.asDiagonal() * r.transpose(), 1e-9);
  EXPECT_LE((mp.com - Eigen::Vector3d(4, 5, 6)).norm(), 1e-13);

  // its equivalent box is the box itself: sides along the principal axes, smallest moment first
  const EquivalentBox eq = equivalent_box(mp);
  EXPECT_LE((eq.half_sizes - Eigen::Vector3d(1.5, 1, 0.5)).norm(), 1e-12);
  EXPECT_LE((eq.principal_moments - Eigen::Vector3d(2500, 5000, 6500)).norm(), 1e-9);
  EXPECT_NEAR(eq.mass, 6000, 1e-9);
  EXPECT_EQ(eq.center, mp.com);
  const Eigen::Matrix3d axes = eq.orientation.toRotationMatrix();
  EXPECT_NEAR(std::abs(axes.col(0).dot(r.col(2))), 1, 1e-12);
  EXPECT_NEAR(std::abs(axes.col(1).dot(r.col(1))), 1, 1e-12);
  EXPECT_NEAR(std::abs(axes.col(2).dot(r.col(0))), 1, 1e-12);
  EXPECT_NEAR(axes.determinant(), 1, 1e-12);
}

TEST(PolyhedronMass, TwoPolyhedraWithTheirOwnDensities) {
  // unit cubes at x 0..1 (1000 kg/m^3) and 1..2 (3000 kg/m^3): m = 4000, com x = 1.25; about
  // the com each cube adds m/6 plus, off the x axis, m d^2 with d = -0.75 and 0.25
  const PolyhedraFile f = read_polyhedra_file(kData + "two_box_payload_colors.txt", true);
  const SolidMass mp = mass_properties(f);
  EXPECT_NEAR(mp.mass, 4000, 1e-10);
  EXPECT_NEAR(mp.volume, 2, 1e-14);
  EXPECT_LE((mp.com - Eigen::Vector3d(1.25, 0.5, 0.5)).norm(), 1e-14);
  const double own = 4000.0 / 6, shift = 1000 * 0.75 * 0.75 + 3000 * 0.25 * 0.25;
  const Eigen::Vector3d diag(own, own + shift, own + shift);
  expect_matrix_near(mp.inertia_about_com, diag.asDiagonal().toDenseMatrix(), 1e-10);

  const Aabb b = bounding_box(f);
  EXPECT_EQ(b.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(b.max, Eigen::Vector3d(2, 1, 1));
}

TEST(PolyhedronMass, CubePayloadFile) {
  // a 0.2 m aluminium cube: 21.6 kg, I = m (0.2^2 + 0.2^2) / 12 = 0.144 kg m^2
  const PolyhedraFile f = read_polyhedra_file(kData + "cube_payload.txt", false);
  const SolidMass mp = mass_properties(f);
  EXPECT_NEAR(mp.mass, 21.6, 1e-12);
  EXPECT_LE(mp.com.norm(), 1e-16);
  expect_matrix_near(mp.inertia_about_com, 0.144 * Eigen::Matrix3d::Identity(), 1e-14);
  const Aabb b = bounding_box(f.polyhedra[0]);
  EXPECT_EQ(b.min, Eigen::Vector3d::Constant(-0.1));
  EXPECT_EQ(b.max, Eigen::Vector3d::Constant(0.1));
}

TEST(PolyhedronMass, MasslessObstacleHasItsVolumeCentroid) {
  const PolyhedraFile f = read_polyhedra_file(kData + "table_obstacle.txt", false);
  const SolidMass mp = mass_properties(f);
  EXPECT_EQ(mp.mass, 0);
  EXPECT_NEAR(mp.volume, 0.8 * 1 * 0.05, 1e-15);
  EXPECT_LE((mp.com - Eigen::Vector3d(0.7, 0, 0.725)).norm(), 1e-15);
  EXPECT_EQ(mp.inertia_about_com, Eigen::Matrix3d::Zero());
  const EquivalentBox eq = equivalent_box(mp);
  EXPECT_EQ(eq.half_sizes, Eigen::Vector3d::Zero());
  EXPECT_EQ(eq.center, mp.com);
}

TEST(PolyhedronMass, OpenPolyhedronIsAnError) {
  Polyhedron p = box({0, 0, 0}, {1, 1, 1}, 1);
  p.faces.erase(p.faces.begin() + 1);  // no lid
  EXPECT_EQ(error_of(p),
            "box.txt:3:1: expected a closed polyhedron with consistently oriented faces, found edge 5->4 "
            "of face 2 with no face on its other side");
}

TEST(PolyhedronMass, InconsistentlyOrientedFaceIsAnError) {
  Polyhedron p = box({0, 0, 0}, {1, 1, 1}, 1);
  std::reverse(p.faces[3].begin(), p.faces[3].end());
  EXPECT_EQ(error_of(p),
            "box.txt:3:1: expected a closed polyhedron with consistently oriented faces, found edge 3->2 "
            "in faces 1 and 4 in the same direction");
}

TEST(PolyhedronMass, FlatPolyhedronIsAnError) {
  Polyhedron p;
  p.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.faces = {{0, 1, 2}, {0, 2, 1}};
  p.where = {"flat.txt", 2, 1};
  EXPECT_EQ(error_of(p), "flat.txt:2:1: expected a polyhedron enclosing a volume, found a volume of 0 m^3");
}

// a second computation of the same quantities: MuJoCo's own mesh inertia, from the mesh
// attributes the MJCF writer will emit. exactmeshinertia (2.2.2 only, never exported): the
// default approximation of 2.2.2 is exact for boxes but not for a tetrahedron (+39% mass)
SolidMass mujoco_mass(const PolyhedraFile& f, Eigen::Vector3d* principal) {
  std::string xml = "<mujoco><compiler exactmeshinertia=\"true\"/><asset>";
  for (size_t i = 0; i < f.polyhedra.size(); ++i) {
    const MjcfMesh m = mjcf_mesh(f.polyhedra[i]);
    xml += "<mesh name=\"m" + std::to_string(i) + "\" vertex=\"" + m.vertex + "\" face=\"" + m.face + "\"/>";
  }
  xml += "</asset><worldbody><body name=\"payload\"><freejoint/>";
  for (size_t i = 0; i < f.polyhedra.size(); ++i) {
    xml += "<geom type=\"mesh\" mesh=\"m" + std::to_string(i) + "\" density=\"" +
           std::to_string(f.polyhedra[i].density) + "\"/>";
  }
  xml += "</body></worldbody></mujoco>";
  const std::string path = ::testing::TempDir() + "polyhedron_mass_test.xml";
  std::FILE* out = std::fopen(path.c_str(), "w");
  std::fputs(xml.c_str(), out);
  std::fclose(out);
  char err[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  std::remove(path.c_str());
  EXPECT_NE(model, nullptr) << err;
  SolidMass mp;
  if (!model) return mp;
  mp.mass = model->body_mass[1];
  mp.com = Eigen::Map<const Eigen::Vector3d>(model->body_ipos + 3);
  *principal = Eigen::Map<const Eigen::Vector3d>(model->body_inertia + 3);
  mj_deleteModel(model);
  return mp;
}

TEST(PolyhedronMass, AgreesWithMuJoCoMeshInertia) {
  PolyhedraFile rotated;
  rotated.polyhedra = {box({-0.5, -1, -1.5}, {0.5, 1, 1.5}, 700),
                       tetrahedron({{1, 1, 1}, {3, 1, 1}, {1, 2, 1}, {1, 1, 4}}, 2000)};
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Eigen::Vector3d(3, -1, 2).normalized()).toRotationMatrix();
  for (auto& v : rotated.polyhedra[0].points) v = r * v;
  for (auto& f : rotated.polyhedra[1].faces) std::reverse(f.begin(), f.end());  // inward faces

  const std::vector<PolyhedraFile> cases = {read_polyhedra_file(kData + "cube_payload.txt", false),
                                            read_polyhedra_file(kData + "two_box_payload_colors.txt", true),
                                            rotated};
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(i);
    const SolidMass ours = mass_properties(cases[i]);
    Eigen::Vector3d mj_principal;
    const SolidMass mj = mujoco_mass(cases[i], &mj_principal);
    // MuJoCo keeps meshes in single precision
    EXPECT_NEAR(mj.mass, ours.mass, 1e-6 * ours.mass);
    EXPECT_LE((mj.com - ours.com).norm(), 1e-6);
    Eigen::Vector3d sorted = mj_principal;
    std::sort(sorted.data(), sorted.data() + 3);
    const Eigen::Vector3d expected = equivalent_box(ours).principal_moments;
    EXPECT_LE((sorted - expected).norm(), 1e-5 * expected.norm()) << sorted.transpose() << " vs " << expected.transpose();
  }
}

// any polyhedra a file can hold give finite mass properties or an InputError, never a crash
TEST(PolyhedronMass, RandomPolyhedraNeverCrash) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-1, 1);
  int solids = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Polyhedron p;
    if (trial % 2 == 0) {
      // a closed tetrahedron of random orientation, flat one time in three
      std::vector<Eigen::Vector3d> v;
      for (int i = 0; i < 4; ++i) v.emplace_back(coord(rng), coord(rng), trial % 3 == 0 ? 0.5 : coord(rng));
      p = tetrahedron(v, 10);
    } else {
      // random faces over random points, seldom closed
      p.density = 10;
      const int n = 3 + static_cast<int>(rng() % 6);
      for (int i = 0; i < n; ++i) p.points.emplace_back(coord(rng), coord(rng), coord(rng));
      const int faces = 1 + static_cast<int>(rng() % 8);
      for (int f = 0; f < faces; ++f) {
        std::vector<int> face(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) face[i] = i;
        std::shuffle(face.begin(), face.end(), rng);
        face.resize(3 + rng() % (n - 2));
        p.faces.push_back(face);
      }
    }
    try {
      const SolidMass mp = mass_properties(p);
      EXPECT_TRUE(std::isfinite(mp.mass) && mp.com.allFinite() && mp.inertia_about_com.allFinite());
      EXPECT_GT(mp.volume, 0);
      ++solids;
    } catch (const InputError&) {
    }
  }
  EXPECT_GT(solids, 500);
}

}  // namespace
}  // namespace d2k
