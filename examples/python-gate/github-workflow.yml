# A GitHub Actions workflow gating a Python force-closure predicate with fcv (docs/gate.md §CI). Copy it to
# .github/workflows/fcv-gate.yml of your repository; it expects this folder's files at examples/python-gate/ and
# fcv's sources at fcv/ (a submodule, or the checkout step below). The job fails when a test case of gate.json
# exceeds its threshold; the JUnit report and the reproducers are kept as an artifact, and annotations point at
# the failing cases.
name: fcv gate
on: [push, pull_request]
jobs:
  fcv-gate:
    runs-on: ubuntu-24.04
    steps:
      - uses: actions/checkout@v4
        with:
          submodules: true
      - name: Build fcv
        run: |
          fcv/scripts/install-deps.sh
          cmake -S fcv --preset default
          cmake --build fcv/build --target fcv
          echo "$PWD/fcv/build" >> "$GITHUB_PATH"
          echo "$PWD/fcv/.venv/bin" >> "$GITHUB_PATH"
      - name: fcv gate
        working-directory: examples/python-gate
        run: fcv gate gate.json --junit fcv-junit.xml --json fcv-gate.json --quiet
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: fcv-gate
          path: |
            examples/python-gate/fcv-junit.xml
            examples/python-gate/fcv-junit-reproducers/
            examples/python-gate/fcv-gate.json
