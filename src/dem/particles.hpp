#pragma once
// Spherical grains as a structure of arrays (house style: SoA particles).
//
// Units (paper Table tab:units): length d (mean diameter), time sqrt(d/g),
// mass m = mass of a grain of diameter d, force m g, torque m g d.
// A grain of diameter d_i has mass (d_i/d)^3 (same material density) and
// moment of inertia I = m d^2/10 (paper, after eq:motion).
// Fixed grains (rough base) keep their mass for reporting but have zero
// inverse mass and zero r^2/I: the integrator never moves them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace sedrans::dem {

// Per-grain records, grouped by what the contact loop reads together: one
// 32-byte record (position + radius) and one 64-byte cache line (velocity,
// surface speed r w, 1/m and r^2/I) per neighbour, and one 64-byte
// line of accumulated force and torque. The arrays stay separate (structure of
// arrays at the level of fields that are used together, as HOOMD's
// pos/vel Scalar4 arrays): splitting them into 16 scalar arrays would cost
// ~16 cache lines per pair instead of a few.
struct alignas(32) PosRad {
  double x, y, z, r;  // [d]
};
// Motion keeps the rotation as the surface speed u = r w (what the contact
// law adds: v_rel = v_i - v_j - (u_i + u_j) x n), and r^2 / I, by which the
// kick turns the load's m = T / r into du = dt/2 (r^2/I) m; omega() gives w.
struct alignas(64) Motion {
  double vx, vy, vz;        // [sqrt(g d)]
  double ux, uy, uz;        // r w [sqrt(g d)]
  double inv_mass;          // 0 for fixed grains
  double r2_inv_inertia;    // r^2 / I [1/m]; 0 for fixed grains or frozen rotation
};
// Load: force F and m = T / r_i, the torque divided by the grain's radius.
// A contact acts on both grains with the same m = F_t x n (n from j to i;
// T_i = -r_i n x F_t, T_j = -r_j n x F_t, contact_pass.hpp), so the contact
// passes add one vector to both and the kick multiplies by r_i / I_i.
struct alignas(64) Load {
  double fx, fy, fz;  // [m g]
  double mx, my, mz;  // [m g]: torque / radius
  double pad0, pad1;
};

struct Particles {
  std::vector<PosRad> pos;
  std::vector<Motion> mot;
  std::vector<Load> load;           // accumulated in the current force evaluation
  std::vector<double> mass;         // [m] = (d_i/d)^3
  std::vector<std::uint8_t> fixed;  // 1: part of the rough base
  std::vector<std::uint32_t> tag;   // insertion index, survives reordering

  std::size_t size() const { return pos.size(); }
  // Bytes held by the per-grain arrays.
  std::size_t bytes() const {
    return pos.size() * sizeof(PosRad) + mot.size() * sizeof(Motion) + load.size() * sizeof(Load) +
           mass.size() * sizeof(double) + fixed.size() + tag.size() * sizeof(std::uint32_t);
  }
  // At most 2^29 grains (NeighborList::inbr8 holds 8 k in 32 bits).
  static constexpr std::size_t max_grains = std::size_t{1} << 29;

  // Append a grain; returns its index. Throws InputError on a diameter <= 0
  // or past max_grains.
  std::size_t add(Vec3 position, double diameter, Vec3 vel = {}, Vec3 omega = {},
                  bool is_fixed = false);
  // Rotation frozen (I -> infinity): the grain slides like a block. Used by
  // the incline test, where a free sphere would roll instead of sticking.
  void freeze_rotation(std::size_t i) { mot[i].r2_inv_inertia = 0.0; }

  Vec3 position(std::size_t i) const { return {pos[i].x, pos[i].y, pos[i].z}; }
  Vec3 velocity(std::size_t i) const { return {mot[i].vx, mot[i].vy, mot[i].vz}; }
  Vec3 omega(std::size_t i) const {  // w = u / r
    const double r = pos[i].r;
    return {mot[i].ux / r, mot[i].uy / r, mot[i].uz / r};
  }
  Vec3 force(std::size_t i) const { return {load[i].fx, load[i].fy, load[i].fz}; }
  double radius(std::size_t i) const { return pos[i].r; }
  double diameter(std::size_t i) const { return 2.0 * pos[i].r; }
  std::vector<double> diameters() const;
  std::size_t mobile_count() const;
  double max_radius() const;
};

}  // namespace sedrans::dem
