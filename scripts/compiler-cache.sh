# Sourced by the build scripts: compile through ccache when it is installed (install.sh
# installs it), so a rebuild, another clone on the same machine or a sanitizer stage that
# compiles what an earlier run compiled takes the objects from the cache. Results are the
# same either way: ccache hands back what the compiler made from the same input.
# CCACHE_BASEDIR makes the cache's keys relative to the checkout, so two clones share them.
cache_flags=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  cache_flags=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
