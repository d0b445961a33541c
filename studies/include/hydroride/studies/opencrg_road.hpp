// A truck's two wheel tracks on an OpenCRG surface (docs/model.md 4.4).
//
// The truck drives along a driving line at a constant lateral offset from the surface's
// reference line; its wheel tracks are half the track width either side of it. Both
// wheels of an axle stand on the same cross section (the axle square to the path), so a
// wheel track is the surface along a line of constant v, and the road distance x is the
// driving line's own arc length: for heading phi(u), s(u) = (u - u0) - v_d (phi(u) -
// phi(u0)) (exact for a line of constant curvature; 0 offset or a straight line: s = u - u0).
//
// Missing cells follow the format's default rule: a NaN height takes the nearest valid
// height of its cross section towards lower v (the right), or towards higher v where
// there is none. Cost: one pass over the cross sections per track.
#pragma once

#include <vector>

#include "hydroride/road.hpp"
#include "hydroride/studies/opencrg_file.hpp"

namespace hydroride::studies {

// Full heights along the line v = v_m (m): the grid interpolated linearly in v between
// its long sections (NaN cells filled as above), plus the reference line's height and
// banking. One per cross section. Throws InputError (naming the surface's file) for a v
// outside the long sections, or a cross section with no valid height at all.
std::vector<double> crg_heights_along(const CrgSurface& surface, double v_m);

// Arc length along the line v = v_m from the first cross section to each (m). Throws
// InputError when the line turns tighter than its offset (s would not increase).
std::vector<double> crg_distance_along(const CrgSurface& surface, double v_m);

struct CrgDrive {
  double lateral_offset_m = 0.0;  // driving line's v (m, left +)
  double track_m = 5.3;           // spacing of the wheel tracks (m)
  double start_u_m = 0.0;         // u under the front axle at x = 0 (m)
};

// The drive's two tracks at x_k = x_start + k dx, k = 0 .. road_sample_count(length, dx)
// - 1: linear in x between cross sections, held at the end values outside the surface,
// heights relative to the mean of the two tracks at x = 0. `surface_end_x_m` is the x of
// the surface's last cross section.
struct CrgRoad {
  RoadProfile profile;
  double surface_end_x_m = 0.0;
};
CrgRoad crg_drive_road(const CrgSurface& surface, const CrgDrive& drive, double x_start_m, double length_m,
                       double dx_m);

}  // namespace hydroride::studies
