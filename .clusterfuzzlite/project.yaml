# ClusterFuzzLite (docs/fuzzing.md §ClusterFuzzLite): fcv's four libFuzzer targets, built by .clusterfuzzlite/build.sh.
language: c++
