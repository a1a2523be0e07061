# ClusterFuzzLite's build image for fcv (docs/fuzzing.md §ClusterFuzzLite). The OSS-Fuzz builder brings clang,
# libFuzzer and the sanitizers; fcv needs a C++20 standard library, CMake >= 3.25 and its libraries from the
# distribution (the list of scripts/install-deps.sh), hence the Ubuntu 24.04 builder.
FROM gcr.io/oss-fuzz-base/base-builder:ubuntu-24-04
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      cmake ninja-build pkg-config python3 patchelf \
      libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev libqhull-dev \
      libcli11-dev libtbb-dev libtomlplusplus-dev nlohmann-json3-dev libglpk-dev libppl-dev libcdd-dev \
      libqsopt-ex-dev
COPY . $SRC/fcv
WORKDIR $SRC/fcv
COPY .clusterfuzzlite/build.sh $SRC/
