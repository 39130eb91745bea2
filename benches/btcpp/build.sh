#!/usr/bin/env bash
# Builds BehaviorTree.CPP from a source checkout with g++ alone (no cmake, no network) and
# links `tick_rate.cpp` against it, for `compare.sh`.
#
#   benches/btcpp/build.sh BTCPP_SRC [OUT_DIR]
#
# BTCPP_SRC is a BehaviorTree.CPP 4.x source tree (for example a `git clone` of
# https://github.com/BehaviorTree/BehaviorTree.CPP at tag 4.10.0, fetched beforehand). The
# Groot2 publisher, the SQLite logger and the curses ManualSelector are left out (they need
# ZeroMQ, SQLite and ncurses, and are optional in its own build too); nothing
# the benchmark trees use depends on them. The objects are cached in OUT_DIR (default
# target/btcpp), so a second build only links.
set -euo pipefail
src=$(cd "${1:?usage: build.sh BTCPP_SRC [OUT_DIR]}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
out=${2:-$here/../../target/btcpp}
mkdir -p "$out/obj"
out=$(cd "$out" && pwd)
version=$(sed -n 's/.*<version>\(.*\)<\/version>.*/\1/p' "$src/package.xml" | head -1)
flags=(-O2 -DNDEBUG -std=c++17 -fPIC -pthread
  "-DBTCPP_LIBRARY_VERSION=\"${version:-unknown}\""
  -I"$src/include" -I"$src/3rdparty" -I"$src/3rdparty/minitrace" -I"$src/3rdparty/tinyxml2"
  -I"$src/3rdparty/minicoro" -I"$src/3rdparty/flatbuffers")
sources=()
while IFS= read -r f; do sources+=("$f"); done < <(
  cd "$src" && ls src/*.cpp src/actions/*.cpp src/controls/*.cpp src/decorators/*.cpp \
    src/loggers/*.cpp 3rdparty/minitrace/minitrace.cpp 3rdparty/tinyxml2/tinyxml2.cpp |
    grep -v -e groot2_publisher -e sqlite_logger -e shared_library_WIN -e manual_node)
objects=()
for f in "${sources[@]}"; do
  o="$out/obj/$(echo "$f" | tr / _).o"
  if [ ! -f "$o" ] || [ "$src/$f" -nt "$o" ]; then
    echo "compiling $f" >&2
    g++ "${flags[@]}" -c "$src/$f" -o "$o"
  fi
  objects+=("$o")
done
g++ "${flags[@]}" "$here/tick_rate.cpp" "${objects[@]}" -ldl -o "$out/tick_rate"
echo "$out/tick_rate (BehaviorTree.CPP ${version:-unknown})"
