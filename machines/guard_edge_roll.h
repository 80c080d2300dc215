#pragma once
// A seed leaving its cell over the end of the guard (kinematic wheel,
// wheel.kinematic_release: guard_edge_roll). The geometric wheel shows how a seed leaves:
// the fin pushes it along the guard at the cell speed until its centre passes the guard's
// end, it tips over the edge and leaves below and behind the cell's release point, already
// falling (docs/wheel.md). Modelled here as a sphere of the seed's equivalent radius r rolling
// without slip over a sharp edge, approaching it at speed v0 (the classic problem of a ball
// rolling off the edge of a table; e.g. Routh, Dynamics of a System of Rigid Bodies, 1905).
//
// With theta the angle of the edge-to-centre line from the guard's normal and g_n the part of
// gravity pressing the seed on the guard, energy gives (rolling: kinetic energy 7/10 m v^2)
//   v^2 = v0^2 + (10/7) g_n r (1 - cos theta),
// and contact ends where the normal force m g_n cos theta - m v^2 / r vanishes:
//   cos theta_d = (10 + 7 v0^2 / (g_n r)) / 17   (theta_d = 0 when v0^2 >= g_n r).
// The seed then leaves at v along the tangent of its circle about the edge, spinning at v / r.
// Assumptions: the fin does no work once the seed tips (it moves with the cell, the tipping
// seed runs ahead of it), no slip at the edge, the seed's shape enters only through r.
// Units SI.

namespace seedtwin::machines {

struct EdgeRollOff {
  double departure_angle = 0.0; // rad, theta_d
  double speed = 0.0;           // m/s relative to the guard at departure
  double time = 0.0;            // s from the centre passing over the edge to departure
};

// approach_speed > 0 (a seed at rest on top of the edge would stay there), radius > 0,
// normal_gravity > 0 (m/s^2).
EdgeRollOff rollOffEdge(double approach_speed, double radius, double normal_gravity);

} // namespace seedtwin::machines
