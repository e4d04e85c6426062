#!/bin/bash
# scripts/check-unity-names must fail on a clash and pass without one: two files of one part that
# each define `helper` in an anonymous namespace, then the same files with distinct names.
set -u
script="$(dirname "$0")/../../scripts/check-unity-names"
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/core"
printf 'namespace vft {\nnamespace {\nint helper() { return 1; }\n}  // namespace\n}  // namespace vft\n' >"$tree/core/a.cpp"
cp "$tree/core/a.cpp" "$tree/core/b.cpp"
if out=$(python3 "$script" "$tree"); then
  echo "check-unity-names passed a tree with a clash:"; echo "$out"; exit 1
fi
echo "$out" | grep -q "'helper' is file-local in 2 files" || { echo "unexpected report: $out"; exit 1; }
sed -i 's/helper/helper_b/' "$tree/core/b.cpp"
python3 "$script" "$tree" || { echo "check-unity-names failed a tree without a clash"; exit 1; }
echo "check-unity-names: fails on a clash, passes without one"
