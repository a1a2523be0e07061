#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build step: $CXX, $CXXFLAGS (with the sanitizer of the job), $LIB_FUZZING_ENGINE and
# $OUT come from the builder; fuzz/build.sh honours all four and writes the targets and their seed corpora
# (<target>_seed_corpus.zip) to $OUT. The static libraries are linked into each target; the shared ones (GMP, MPFR,
# TBB, qhull, GLPK, cddlib, PPL, QSopt_ex) are copied beside them, as the runner image does not have them.
cd "$SRC/fcv"
bash fuzz/build.sh
mkdir -p "$OUT/lib"
for t in fuzz_contacts_parser fuzz_planar_differential fuzz_planar_batch fuzz_spatial_differential; do
  ldd "$OUT/$t" | awk '/=> \// {print $3}' | grep -Ev '/(libc|libm|libpthread|libdl|librt|libstdc\+\+|libgcc_s)\.so' |
    xargs -r cp -n -t "$OUT/lib"
  patchelf --set-rpath '$ORIGIN/lib' "$OUT/$t"
done
