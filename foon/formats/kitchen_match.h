#pragma once
/// Which objects of a FOON the objects of a kitchen or of a goals file are, compared in the
/// FOON's own object model (Foon::model(); own_object_model in formats.h chooses it).
///
/// The course's model (ObjectModel::assignment) compares the course's four fields, by its
/// key (identity.h), as it always has; an object's relations count there as the course's
/// model counts such states of a node (the last related object is the container).
///
/// The lab's level 3 compares every state. A kitchen's object K is the FOON's object N when
///   - their labels are equal, and their plain states (in any order), kitchen-spelled;
///   - each relation K says is a state of N of that word, with that related object, or
///     those ingredients in any order;
///   - K's ingredients, when it lists some, are those of one more state of N with a list
///     (`contains {..}` as the FOON writes it);
///   - K's container, when it has one, is the related object of one more state of N,
///     whatever its word (in, on, with, ...: the course's model does not say which);
///   - and N has no other state with a related object, nor another list with something in it.
/// So an object written in the course's shape, with no relation, is a node whose relations
/// are only its container and what it contains, as the course's model sees that node:
/// `bread` on the baking tray is not the bread `covered [aluminium foil]` on it. Level 1
/// and level 2 FOONs are compared as level 3, by each object's first node.

#include <cstddef>
#include <vector>

#include "foon/core/foon.h"

namespace foon {

/// Whether the FOON's object is `wanted`, in the FOON's model (see above).
bool is_object(const Foon& foon, std::size_t object, const AssignmentObject& wanted);

/// Whether the FOON's object has at least what `wanted` says (how a goal of a few states
/// finds its nodes among those of its label): every plain state, relation, ingredient and
/// the container of `wanted`; at level 3 a relation's list and the ingredients need only
/// be among the state's. The label is the caller's to compare (a goal's may be typed in
/// another Unicode form than the FOON's).
bool has_at_least(const Foon& foon, std::size_t object, const AssignmentObject& wanted);

/// For each object of the FOON, 1 when it is an object of the kitchen, else 0. One pass
/// over the objects and a look-up by each item, whatever the model.
std::vector<char> kitchen_objects(const Foon& foon, const std::vector<AssignmentObject>& kitchen);

}  // namespace foon
