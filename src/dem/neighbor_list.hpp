#pragma once
// Cell grid (2D grid in the quasi-2D layout) + Verlet half list with skin,
// carrying the per-pair contact history (tangential displacement) across
// rebuilds. Rows are sorted by j so the history is matched by a merge walk.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace sedrans::dem {

// Per-grain skins (adaptive): a pair (i, j) is listed when its gap is below
// s_i + s_j, and the list is rebuilt as soon as one grain has moved by more
// than its own s_i since the build. Then a pair left out cannot touch before
// the next build (its gap shrank by at most s_i + s_j). Slow grains get
// s_i = skin/2 (the usual half skin of a Verlet list); a fast grain gets
// s_i = |v_i| fast_time, up to max_skin, so that a saltating grain (tens of
// sqrt(g d) in air) no longer forces a rebuild every few steps: the bed's
// pairs are the same as with the uniform skin, and the few fast grains, in
// the dilute layer, have a few more candidates, found by a wider stencil.
// The forces are the same either way (only touching pairs act), so the
// trajectories do not depend on the skins beyond the timing of rebuilds.
struct NeighborList {
  int hist_dim = 3;                  // 1 in quasi-2D (scalar along the tangent), 3 in 3D
  double skin = 0.2;                 // [d] pair skin of two slow grains (s_i = skin/2 each)
  double fast_time = 0.0;            // [sqrt(d/g)] s_i = |v_i| fast_time for fast grains (0: uniform skin)
  // [d] cap of s_i. 5 d rather than 1 d: in developed saltation grains fly
  // at up to ~60 sqrt(g d), 1 d in about 11 steps, so a 1 d cap makes the
  // fastest grains trigger nearly every rebuild; with 5 d the rebuilds come
  // about three times less often for a negligible growth of the listed pairs.
  // (The pair cutoff is also kept below half the periodic box, see build().)
  double max_skin = 5.0;
  std::vector<double> inv_s2;        // 1/s_i^2 of the last build, per grain (rebuild when |dx_i|^2 inv_s2 > 1)
  std::vector<std::uint32_t> start;  // CSR row starts, size N+1
  std::vector<std::uint32_t> nbr;    // j > i
  std::vector<double> hist;          // hist_dim per entry
  std::vector<double> x0, y0, z0;    // positions at the last build
  long builds = 0;

  // ---- inner level (a second, tighter list inside this one) ----
  // The contact pass walks only the inner list: the listed pairs whose gap
  // was below q_i + q_j at the inner build, with q_i = inner_skin/2 for slow
  // grains and |v_i| inner_time for fast ones (at most s_i). It is rebuilt
  // from the outer list (no cell search) as soon as one grain has moved by
  // more than its q_i since the inner build, and after every outer build.
  // Every touching pair is in it (a pair left out had a gap >= q_i + q_j and
  // each grain moved by at most its q_i), and the walk keeps the outer order,
  // so the touching pairs are met in the same order as in the outer list:
  // the forces, hence the trajectories, are bit-identical with or without it
  // (test inner_list_leaves_trajectories_bit_identical). A pair dropped at an
  // inner build does not touch; its history is cleared then. On a settled bed
  // (peer scene) it lists 2.7 of the 4.4 outer entries per grain.
  // [d] pair inner skin of two slow grains (0: the inner list is the outer
  // list). 0.01 rather than 0.02: on the settled peer scene fewer entries
  // per grain (2.7 against 2.9) outweigh the more frequent inner builds; a
  // smaller skin gains nothing more. Transport runs switch the inner list off.
  double inner_skin = 0.01;
  double inner_time = 0.0;           // [sqrt(d/g)] q_i = |v_i| inner_time for fast grains (System: 10 dt)
  // Whether the next inner builds make a tighter list (System switches it
  // off while inner builds come too often to pay, see inner_min_steps).
  bool inner_active = true;
  std::vector<double> s_out;         // s_i of the last outer build
  std::vector<std::uint32_t> istart;  // CSR row starts of the inner list, size N+1
  std::vector<std::uint32_t> inbr;    // j of each inner entry
  std::vector<std::uint32_t> ik;      // its index in nbr / hist (outer entry)
  std::vector<std::uint32_t> irow;    // its row i (the 3D pass walks the entries four at a time, across rows)
  // inbr and irow times 8, for the AVX-512 pass: a grain k's PosRad is at
  // byte 4 (8 k) of its array, its Motion and Load at byte 8 (8 k), so the
  // pass addresses them with scaled operands instead of a shift per index
  // (about a tenth of its instructions). 8 bytes more per inner entry.
  std::vector<std::uint32_t> inbr8, irow8;
  std::vector<double> xi0, yi0, zi0, inv_q2;  // positions and 1/q_i^2 at the inner build
  // The history of each inner entry (hist_dim values each) in inner order:
  // the contact passes read and write it there (contiguous, no index into
  // hist). In 3D the entries are stored in blocks of eight, component by
  // component (x of entries 8b..8b+7, then y, then z: component c of entry e
  // at ihist[hist_at(e) + 8 c]), so that the vector passes read and write
  // each component of eight (or four) entries as one register, without the
  // transposes of (x, y, z) triples. In quasi-2D entry e is at e.
  // build_inner() fills it from `hist`; sync_hist() writes it back
  // (build() does that first; System before an inner build and a reorder).
  // Outer entries that are not in the inner list have zero history (cleared
  // at the inner build), so after sync_hist() `hist` is the whole state.
  std::vector<double> ihist;
  static constexpr std::size_t hist_lane = 8;  // stride between components of one entry (3D)
  static std::size_t hist3_at(std::size_t e) { return 24 * (e / 8) + e % 8; }
  std::size_t hist_at(std::size_t e) const { return hist_dim == 3 ? hist3_at(e) : e; }
  // ihist's size for `entries` inner entries (3D: whole blocks of eight).
  std::size_t hist_size(std::size_t entries) const { return hist_dim == 3 ? 24 * ((entries + 7) / 8) : entries; }
  void sync_hist();
  // `hist` as sync_hist() would leave it, into out (for const readers: checkpoint, energy).
  void synced_hist(std::vector<double>& out) const;
  void write_inner_hist(std::vector<double>& h) const;  // (the two above)
  // Forget the inner level (after sync_hist(): nothing is lost) until the
  // next build_inner() or build(); the passes must not run meanwhile.
  void drop_inner() {
    istart.clear(); inbr.clear(); ik.clear(); irow.clear(); ihist.clear(); inbr8.clear(); irow8.clear();
  }
  long inner_builds = 0;
  // The inner level as a checkpoint restores it (System::load): the outer
  // entries it keeps (`kept`, ascending), the positions and 1/q_i^2 of its
  // build and the outer skins s_i, exactly as they were, so that the next
  // inner builds come at the same steps and keep the same entries as in the
  // run that was saved (a threaded pass cuts its work units by the inner
  // entries: another inner list, other sums). The histories come from `hist`
  // (saved synced). Returns false where the data do not fit the outer list.
  bool restore_inner(const std::vector<std::uint32_t>& kept, std::vector<double> xi, std::vector<double> yi,
                     std::vector<double> zi, std::vector<double> iq2, std::vector<double> s);
  // Rebuild the inner level from the outer list at the current positions.
  // Valid while no grain moves q_i from here if the outer list holds every
  // pair that comes that close meanwhile: inner_fits().
  // Its two passes are split between `threads` threads (the same list for any).
  void build_inner(const Particles& p, const Domain& dom, int threads = 1);
  // Whether an inner level built now stays inside the outer list until it
  // is stale: |x_i - x0_i| + q_i <= s_i for every mobile grain, with the
  // q_i the build would use (one pass over the grains; false on NaN).
  bool inner_fits(const Particles& p, const Domain& dom) const;
  // q_i of grain i at an inner build now (s: its outer skin s_i).
  double next_inner_skin(const Motion& m, double s) const;
  // Set where an inner level was built from an outer list that did not fit
  // it (System::rebuild_inner_level): the next kick-drift rebuilds the lists
  // before any force is computed from them. build_inner() clears it.
  bool inner_stale = false;

  // scratch reused by build() (no allocation or page faults per rebuild)
  struct Scratch {
    std::vector<std::uint32_t> cell_of, cstart, cell_items, fill, start, nbr, row;
    std::vector<std::int32_t> cxyz;  // cell coordinates per grain
    std::vector<PosRad> cpos;        // positions in cell order
    std::vector<double> sk;          // s_i of the build
    std::vector<double> skc;         // s_i in cell order
    std::vector<std::uint64_t> extra;  // pairs (i << 32 | j) found by the wide stencil of fast grains
    std::vector<double> hist;
    std::vector<std::uint8_t> keep;  // build_inner: the outer entries kept
  } scratch;

  std::size_t pair_count() const { return nbr.size(); }
  // Bytes held by the list's state (both levels; not the build scratch).
  std::size_t state_bytes() const {
    std::size_t b = 0;
    auto add = [&b](const auto& v) { b += v.size() * sizeof(v[0]); };
    for (const auto* v : {&inv_s2, &hist, &x0, &y0, &z0, &s_out, &xi0, &yi0, &zi0, &inv_q2, &ihist}) add(*v);
    for (const auto* v : {&start, &nbr, &istart, &inbr, &ik, &irow, &inbr8, &irow8}) add(*v);
    return b;
  }
  // Rebuild from the current positions; history of pairs still listed is
  // kept (the inner level's build on `threads` threads).
  void build(const Particles& p, const Domain& dom, int threads = 1);
};

}  // namespace sedrans::dem
