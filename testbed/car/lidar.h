#pragma once
// Lidar in the reference's conventions (spec §8.3): bins counted counter-clockwise from the car's
// left, so straight ahead is the boundary of bins 11|12 with 16 bins. Inputs here are in the
// heading frame (x forward, y left).
namespace usc {

// Reference angle in [0, 2pi) of a heading-frame vector.
double lidar_angle(double fx, double ly);
// Adds one object at heading-frame offset (fx, ly) to a pseudo-lidar group (max-combined, aliased).
void pseudo_lidar_add(double* bins, int n_bins, double max_dist, bool alias, double fx, double ly);
// Heading-frame angle of the centre of bin k (for the ray-cast lidar).
double lidar_bin_centre_heading(int k, int n_bins);

}  // namespace usc
