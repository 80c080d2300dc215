#pragma once
// The contact histories of the listed soil-soil pairs, one entry per pair of the neighbour
// list, kept as separate arrays by the part of the history each law reads. Why: the pair
// loop touches the histories of every touching pair each step, and at 50 000 spheres and more
// they no longer fit the cache; Hertz-Mindlin without rolling resistance reads and writes only
// the tangential spring (24 bytes), EEPA with type-A rolling adds its 32 bytes of plastic
// state, and only the type-C rolling spring uses the third array. A whole ContactHistory is
// 80 bytes. Internal to soil/bed/.

#include "soil/contact/contact.h"

#include <cstddef>
#include <vector>

namespace seedtwin::soil {

// The EEPA part of ContactHistory (soil/contact/eepa.h).
struct PlasticPairState {
  double max_overlap = 0.0;        // m
  double plastic_overlap = 0.0;    // m
  double adhesive_stiffness = 0.0; // N/m^chi
  bool adhesive_branch = false;
};

struct PairHistories {
  std::vector<Vec3> tangential_spring; // N
  std::vector<PlasticPairState> plastic;
  std::vector<Vec3> rolling_spring; // N m
  // Only type-C rolling resistance stores a rolling spring (soil/contact/tangential_spring.h;
  // type A and none return a zero one): without it the array is left empty.
  bool keeps_rolling_spring = true;

  // `count` fresh histories (a contact that has not touched yet).
  void assign(std::size_t count) {
    tangential_spring.assign(count, Vec3::Zero());
    plastic.assign(count, PlasticPairState{});
    rolling_spring.assign(keeps_rolling_spring ? count : 0, Vec3::Zero());
  }
  std::size_t size() const { return tangential_spring.size(); }

  ContactHistory get(std::size_t pair) const {
    ContactHistory history;
    const PlasticPairState& state = plastic[pair];
    history.max_overlap = state.max_overlap;
    history.plastic_overlap = state.plastic_overlap;
    history.adhesive_stiffness = state.adhesive_stiffness;
    history.adhesive_branch = state.adhesive_branch;
    history.tangential_spring = tangential_spring[pair];
    if (keeps_rolling_spring) {
      history.rolling_spring = rolling_spring[pair];
    }
    return history;
  }

  void set(std::size_t pair, const ContactHistory& history) {
    plastic[pair] = PlasticPairState{history.max_overlap, history.plastic_overlap,
                                     history.adhesive_stiffness, history.adhesive_branch};
    tangential_spring[pair] = history.tangential_spring;
    if (keeps_rolling_spring) {
      rolling_spring[pair] = history.rolling_spring;
    }
  }

  void reset(std::size_t pair) { set(pair, ContactHistory{}); }
};

} // namespace seedtwin::soil
