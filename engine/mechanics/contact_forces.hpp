// Forces of every contact (SPEC.md §3.2, §3.3, §5.4): geometry update, adhesion coefficient,
// pressure-driven collision, anchor update, the adhesion spring-damper with sliding, and the
// removal of contacts whose disk area reached 0. This is phase 6c of the step (SPEC §5.1).
#pragma once

#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"

namespace benthic {

// The adhesion coefficient of a contact (SPEC 5.4): a cell answers 1 when it is not solid or
// already has a real adhesion with its partner, else 0; alpha is the smaller answer.
double adhesion_coefficient(bool solid_a, bool solid_b, bool was_real_adhesion);

// The forces of every contact, and with them V (with the new planes and radii) and the free
// areas (A minus the new disks) of every cell, in one pass over the contacts: V and the free
// areas read only the planes, disks and radii, which are final once a contact is updated, and
// A, which the pressure and radius update after this does not change.
void apply_contact_forces_and_measure(CellStore& cells, std::vector<Contact>& contacts,
                                      const WorldParams& params);

// Places both anchors of a new contact at the centre of its contact disk.
void init_anchors(Contact& c, const CellStore& cells);

}  // namespace benthic
