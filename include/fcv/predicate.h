/* fcv/predicate.h — the C ABI of an fcv plugin: a force-closure predicate of yours, built as a shared library and
 * run by fcv beside its exact oracle (`--method plugin:NAME=path/libx.so`, or a gate config's `plugin = "…"`).
 * The contract of every entry point is in docs/external-methods.md §Plugin ABI; this header is that section's
 * declarations. Plain C99, no fcv headers, no link dependency: a plugin needs this file only.
 *
 * fcv loads the library with dlopen, checks fcv_predicate_abi() == FCV_PREDICATE_ABI_VERSION, calls fcv_init once,
 * then for each contact set: fcv_begin_set, any number of fcv_decide_* calls (possibly from several threads at
 * once on distinct batches, unless fcv_predicate_flags() has FCV_FLAG_SERIAL), fcv_end_set; fcv_fini once at the
 * end. Every entry point but fcv_predicate_abi and one fcv_decide_* is optional. */
#ifndef FCV_PREDICATE_H
#define FCV_PREDICATE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FCV_PREDICATE_ABI_VERSION 1u

#if defined(_WIN32)
#define FCV_EXPORT __declspec(dllexport)
#else
#define FCV_EXPORT __attribute__((visibility("default")))
#endif

/* One verdict per quadruple, one byte each. FCV_FAILED: your own machinery failed (a hull or solver error); fcv
 * counts it apart and judges it as "not FC". Any other byte is a malformed answer (an error naming the batch). */
enum { FCV_NOT_FC = 0, FCV_FC = 1, FCV_FAILED = 2 };

/* Bits of fcv_predicate_flags(). */
enum { FCV_FLAG_SERIAL = 1u /* never call fcv_decide_* concurrently */ };

/* A contact set, as fcv read it from a contacts file (docs/formats.md §Contacts): every number is the double of the
 * file. Contact i is contacts[i*2*dim .. i*2*dim + 2*dim - 1]: its point (dim doubles) then its inward normal
 * (dim doubles): px py nx ny in dim 2, px py pz nx ny nz in dim 3. */
typedef struct fcv_contact_set {
  uint32_t dim;            /* 2: planar frictionless; 3: spatial with Coulomb friction mu */
  uint32_t reserved;       /* 0 */
  uint64_t n;              /* number of contacts */
  const double* contacts;  /* n * 2 * dim doubles */
  double mu;               /* friction coefficient (0 in dim 2) */
  const char* object;      /* the file's object name ("" when it has none); UTF-8, NUL-terminated */
  void* user;              /* yours: set it in fcv_begin_set, read it in every later call on this set */
} fcv_contact_set;

/* Required: return FCV_PREDICATE_ABI_VERSION. */
FCV_EXPORT uint32_t fcv_predicate_abi(void);

/* Optional: called once after loading, with the `arg` of the method's declaration ("" when none). Nonzero: the
 * plugin cannot run (fcv stops with exit 2, printing fcv_last_error() when defined). */
FCV_EXPORT int fcv_init(const char* arg);
/* Optional: called once before unloading. */
FCV_EXPORT void fcv_fini(void);
/* Optional: FCV_FLAG_* bits. */
FCV_EXPORT uint32_t fcv_predicate_flags(void);

/* Optional: a new contact set; precompute here (wrenches, ...), keep your state in set->user. Nonzero: error. */
FCV_EXPORT int fcv_begin_set(fcv_contact_set* set);
/* Optional: the set is done; free set->user. */
FCV_EXPORT void fcv_end_set(fcv_contact_set* set);

/* At least one of the two (a plugin that defines both serves both domains; a declaration's dim chooses one).
 * quads: count * 4 contact indices, each quadruple ascending (i < j < k < l), indices into the set.
 * verdicts: count bytes to fill with FCV_NOT_FC, FCV_FC or FCV_FAILED.
 * Return 0; nonzero means the whole batch failed (fcv stops with exit 1, naming the method and the batch). */
FCV_EXPORT int fcv_decide_planar(const fcv_contact_set* set, uint64_t count, const uint32_t* quads,
                                 uint8_t* verdicts);
FCV_EXPORT int fcv_decide_spatial(const fcv_contact_set* set, uint64_t count, const uint32_t* quads,
                                  uint8_t* verdicts);

/* Optional (dim 2): the wrench of every contact as your code rounds it, n * 3 doubles (fx fy torque), so that fcv
 * can attribute a fault to your wrenches (the exact verdict on them already differs from the oracle) or to the
 * rest of your code (docs/external-methods.md §Attribution). Return 0; nonzero: no wrenches (not an error). */
FCV_EXPORT int fcv_planar_wrenches(const fcv_contact_set* set, double* wrenches);

/* Optional: a message for the last nonzero return (static or thread-local storage; fcv copies it). */
FCV_EXPORT const char* fcv_last_error(void);

#ifdef __cplusplus
}
#endif

#endif /* FCV_PREDICATE_H */
