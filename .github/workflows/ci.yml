# The project's CI on GitHub Actions: .ci/run (format check, all builds and
# tests, then the regression gate) in a Debian 12 container, as on the
# project's own CI. The gate's Markdown summary, compare.json and the fresh
# runs' comparison sheets are uploaded whether the gate passed or not.
# Without ../shared/scenes (a fork) the gate compares the built-in scenes
# and lists the shared references as skipped.
name: ci
on:
  push:
  pull_request:
jobs:
  ci:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: Tools the checkout needs
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Trust the checkout (container user differs)
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - name: .ci/run
        run: bash .ci/run
      - name: Gate summary on the job page
        if: always()
        run: if [ -f build/gate/gate.md ]; then cat build/gate/gate.md >> "$GITHUB_STEP_SUMMARY"; fi
      - name: Upload the gate's results
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: regression-gate
          if-no-files-found: warn
          path: |
            build/gate/gate.md
            build/gate/compare.json
            build/gate/runs/*/comparison.png
            build/gate/runs/*/summary.txt
