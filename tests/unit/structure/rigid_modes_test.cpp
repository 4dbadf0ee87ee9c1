// free_rigid_motions: which rigid motions a body's prescribed components leave free, 2D and 3D.
#include "ryushi/structure/rigid_modes.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ryushi::structure {
namespace {

/// A block of n^dim particles at unit spacing, and which components are prescribed.
template <int dim>
struct Block {
  std::vector<Vec<dim>> x;
  std::vector<std::uint8_t> fixed;
  std::vector<Index> all;
  explicit Block(int n) {
    const int count = dim == 2 ? n * n : n * n * n;
    for (int k = 0; k < count; ++k) {
      Vec<dim> p;
      p[0] = k % n;
      p[1] = (k / n) % n;
      if constexpr (dim == 3) p[2] = k / (n * n);
      x.push_back(p);
      all.push_back(k);
    }
    fixed.assign(x.size(), 0);
  }
  /// Components `mask` of the particles with x_axis == value.
  void hold(int axis, Real value, std::uint8_t mask) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i][axis] == value) fixed[i] |= mask;
  }
  std::vector<std::string> free() const { return free_rigid_motions<dim>(x, fixed, all); }
};

using Motions = std::vector<std::string>;

TEST(RigidModes, ClampedFaceHoldsA2dBlock) {
  Block<2> b(4);
  b.hold(0, 0, 0b11);
  EXPECT_EQ(b.free(), Motions{});
}

TEST(RigidModes, RollersOnOneFaceLeaveTheSlide) {
  Block<2> b(4);
  b.hold(0, 0, 0b01);  // u_x = 0 on x = 0
  EXPECT_EQ(b.free(), Motions{"translate along y"});
}

TEST(RigidModes, OneHeldParticleLeavesTheRotationAboutIt) {
  Block<2> b(4);
  b.fixed[5] = 0b11;  // the particle at (1, 1)
  EXPECT_EQ(b.free(), Motions{"rotate about the point (1, 1)"});
}

TEST(RigidModes, NothingHeldLeavesEveryMotion) {
  Block<2> b(3);
  EXPECT_EQ(b.free(), (Motions{"translate along x", "translate along y", "rotate about the point (1, 1)"}));
}

TEST(RigidModes, TwoMirrorPlanesAndOneRollerHoldAQuarterPlate) {
  // u_x = 0 on x = 0 and u_y = 0 on y = 0 (two symmetry planes): held in 2D.
  Block<2> b(4);
  b.hold(0, 0, 0b01);
  b.hold(1, 0, 0b10);
  EXPECT_EQ(b.free(), Motions{});
}

TEST(RigidModes, ClampedFaceHoldsA3dBlock) {
  Block<3> b(3);
  b.hold(2, 0, 0b111);
  EXPECT_EQ(b.free(), Motions{});
}

TEST(RigidModes, NormalComponentOnAFaceLeavesTwoSlidesAndTheSpinIn3d) {
  // u_z = 0 on z = 0 holds the translation along z and the rotations about x and y.
  Block<3> b(3);
  b.hold(2, 0, 0b100);
  EXPECT_EQ(b.free(), (Motions{"translate along x", "translate along y", "rotate about the axis along z through (1, 1, 1)"}));
}

TEST(RigidModes, ParticlesOnALineLeaveTheSpinAboutIt) {
  // Every component held on the line x = y = 0 (along z): the block turns about that line.
  Block<3> b(3);
  for (std::size_t i = 0; i < b.x.size(); ++i)
    if (b.x[i][0] == 0 && b.x[i][1] == 0) b.fixed[i] = 0b111;
  EXPECT_EQ(b.free(), Motions{"rotate about the axis along z through (0, 0, 1)"});
}

}  // namespace
}  // namespace ryushi::structure
