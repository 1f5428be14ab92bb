#pragma once
// The grain-grain contact passes over the inner neighbour list (internal to
// src/dem; System::compute_forces calls them per thread row range).
//
// Pair law (n from j to i, v_rel of i relative to j at the contact point):
//   v_rel = v_i - v_j - (r_i w_i + r_j w_j) x n,  v_n = v_rel.n,  v_t = v_rel - v_n n
//   F_n = NormalLinear::force(delta, v_n), F_t = TangentialSpring (history per pair)
//   F_i = F_n n + F_t = -F_j,   T_i = -r_i n x F_t,   T_j = -r_j n x F_t
// Both grains get the same m = T / r = F_t x n (Load): the passes add F and m
// to grain i, -F and m to grain j, and the kick adds dt/2 (r^2/I) m to u = r w.
// Quasi-2D: x-z plane, rotation about y, tangent t = (n_z, -n_x), (n x t)_y = 1,
// so v_t = (v_i - v_j).t - (r_i w_i + r_j w_j) and m_y = -F_t for both grains.
//
// Three forms, the same values to the last bit (test
// vector_and_scalar_gather_scatter_agree): on x86-64 with AVX a fused pass
// (four and four inner entries in registers; eight and eight where the
// CPU has AVX-512), elsewhere a batched pass with a
// compiler-vectorised kernel (contact_pass.cpp).
#include <cstddef>
#include <cstdint>

#include "dem/contact/contact_model.hpp"
#include "dem/domain.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace sedrans::dem::detail {

// Where a thread's contact forces go: grains below `hi` straight into the
// load array (a thread owns the rows [lo, hi), and j > i, so no other thread
// writes there), grains from `hi` on into a small private spill buffer that
// is added after the loop: grain k >= hi at spill[slot[k - hi]], one slot
// per grain that the thread's rows reach (System::RowSplit). Few rows reach
// past hi, but they reach far: the periodic neighbours of the first rows
// are the last grains.
struct Sink {
  Load* main;
  std::size_t hi;
  Load* spill;  // nullptr: no grain at or past hi is reached
  const std::uint32_t* slot;
  Load& at(std::size_t k) const { return k < hi ? main[k] : spill[slot[k - hi]]; }
};

// Contact forces of the rows [i0, i1) into acc, histories advanced by h
// (h = 0: forces only). 3D (periodic in x and y) and quasi-2D (x-z plane).
void contact_rows_3d(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl, double h,
                     std::size_t i0, std::size_t i1, const Sink& acc);
void contact_rows_2d(const Particles& p, const Domain& dom, const ContactModel& m, NeighborList& nl, double h,
                     std::size_t i0, std::size_t i1, const Sink& acc);

}  // namespace sedrans::dem::detail
