// checker/src/fate.hpp -- the checker's own window-fate tiling: the fate (freeze, enter a proven
// set, leave the window) of every speed of a window, for every parameter of a box. Used by the
// basin_boundary check (basin.cpp) and by the window classes of region rows (regions.cpp).
#pragma once

#include <string>
#include <vector>

#include "model.hpp"

namespace fogcheck {

/// A seed of the tiling: an interval of speeds whose every point is known to have the fate within
/// `depth` steps (a proven band J: 0; the speeds above a proven freeze: 1; the outside of a window
/// that is left: 0). Its ends are exact doubles; an open end excludes the end point (the outside
/// (-inf, W.lo) of a window does not contain W.lo, which belongs to the window).
struct Seg {
  double lo, hi;
  int depth;
  bool lo_open = false, hi_open = false;
};

/// The step over W x the parameter balls of q, with f by the mean-value form in the boxed phi,
/// tau_l, tau_r (the step at the box centre, tight in w by step_box, plus df/dq over W x box (the
/// series of step_jet along that parameter) times (Q - q_c)), intersected with the direct
/// enclosure. Without such a box: step_box.
StepBox step_over_box(const Params& q, const Consts& cb, const Ball& W);

/// Fate of every speed of the window [wlo, whi] for every parameter of q, by a tiling that grows a
/// proven set S: S starts as `seeds`. A piece P of the window joins S when every point of P freezes
/// (allowed only with `freeze_ok`) or steps (verified) into S, i.e. its image enclosure is covered
/// by the seeds and S; then its points have the fate after at most 1 + (the steps of the parts of S
/// the image meets). Pieces straddling the freezing boundary (with freeze_ok) use straddle_box's
/// enclosure of their stepping points' images; with `curve` (and freeze_ok) pieces whose step is
/// undecided or whose image is wide (more than 1.5 times the piece and 1e-3) get their images from
/// the crossing curve (crossing_images, a union of intervals): the window classes of region rows
/// over parameter boxes at the freezing boundary need it, the basin windows are cheaper without. Passes alternate in direction until nothing joins,
/// then the pieces still open are halved (down to 2^-32 of the window, at most 4000 pieces): with
/// halve_all every open one; else the undecided ones if any, else the blocking ones (an image wider
/// than 1.5 times its piece, or meeting its piece), else every open one. By
/// induction on the order pieces join S, every point of the window has the fate within `steps`
/// (returned) steps. A stepping piece mapped into itself refutes the fate (Brouwer: a fixed point
/// there walks forever); `why` says so, or what could not be proven.
/// `gaps`: the n0 start pieces tile only the part of the window the seeds leave uncovered (else
/// the whole window, seeded pieces included).
/// `target` (>= 0): once every piece has joined with a count above it, the count is lowered by
/// refinement: from each piece over the target, back along its critical pieces (those its images
/// meet that attain its count), the pieces not small against their drift |mid f(P) - mid P| are
/// halved, and a straddling piece gets its stepping points' images from the crossing curve (with
/// freeze_ok); the others keep their images, and the tiling joins again from the seeds. Stops at
/// the target, after two refinements without a lower count, or at the piece cap; the lowest
/// complete count is returned (a failure during a refinement leaves it standing).
bool window_fate(const Params& q, double wlo, double whi, const std::vector<Seg>& seeds, bool freeze_ok, int n0, int& steps,
                 std::string& why, bool curve = false, bool halve_all = true, bool gaps = true, int target = -1);

/// window_fate with a stated bound on the steps: a tiling's count is an upper bound that depends
/// on the tiling (a piece inherits 1 + the largest count of the pieces its image meets; a finer
/// start tiling usually lowers it, not always), so where the count exceeds the stated bound the
/// window is refined toward the bound (window_fate's `target`) and, if that is not enough, tiled
/// again (64, 256, 1024 start pieces, halving every open piece, each first over the seeds' gaps and
/// then over the whole window; with `curve` first 64 halving only the blocking ones) before the
/// bound is called not confirmed.
bool fate_within(const Params& q, double wlo, double whi, const std::vector<Seg>& seeds, bool freeze_ok, int max_steps,
                 std::string& why, bool curve = false);

}  // namespace fogcheck
