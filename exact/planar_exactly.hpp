// exact/planar_exactly.hpp — the planar float methods evaluated exactly: the same algorithm text (algo/) on exact
// numbers, for the attribution of their faults (docs/faults.md §Attribution). One quadruple at a time; the
// enumerators' whole-set runs are exact/findints_exact.hpp.
#pragma once
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::ex {

bool naive_exactly(const ContactSet& cs, const Quad& q);            // naive, naive-ld, naive-fma
bool naive_corrected_exactly(const ContactSet& cs, const Quad& q);  // naive-corrected
// The whole set and one shard of the naive variants evaluated exactly, from the lexicographic table of exact signs (the same
// decision as naive_exactly on every quadruple; tests/test_shards.cpp checks it).
void naive_exactly_all(const ContactSet& cs, BitVec& out, const Progress& progress);  // colex, whole set
void naive_corrected_exactly_all(const ContactSet& cs, BitVec& out, const Progress& progress);
void naive_exactly_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress);
void naive_corrected_exactly_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress);
bool qd_exactly(const ContactSet& cs, const Quad& q);               // qd

}  // namespace fcv::ex
