# A GitLab CI job gating a Python force-closure predicate with fcv (docs/gate.md §CI). Include it from your
# .gitlab-ci.yml; it expects this folder at examples/python-gate/ and fcv's sources at fcv/. GitLab shows the JUnit
# report in the merge request; the reproducers of failing cases are kept as artifacts.
fcv-gate:
  image: debian:bookworm
  variables:
    GIT_SUBMODULE_STRATEGY: recursive
  before_script:
    - fcv/scripts/install-deps.sh
    - cmake -S fcv --preset default && cmake --build fcv/build --target fcv
    - export PATH="$PWD/fcv/build:$PWD/fcv/.venv/bin:$PATH"
  script:
    - cd examples/python-gate
    - fcv gate gate.json --junit fcv-junit.xml --quiet
  artifacts:
    when: always
    reports:
      junit: examples/python-gate/fcv-junit.xml
    paths:
      - examples/python-gate/fcv-junit-reproducers/
