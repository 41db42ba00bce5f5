#!/usr/bin/env bash
# Builds the Debian package, unpacks it into a staging root and runs the programs from there.
# usage: test_package.sh BUILD_DIR
set -euo pipefail
build=$1
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls -t "$build"/seeker_*.deb | head -1)
info=$(dpkg-deb --info "$deb")
for dep in libtorch libqt6widgets6 libbox2d libsqlite3 libopenblas0-openmp; do
  grep -q "Depends:.*$dep" <<<"$info" || { echo "FAIL: the package does not depend on $dep"; exit 1; }
done
dpkg-deb -x "$deb" "$stage"
for f in usr/bin/seeker usr/bin/seeker-cli usr/share/applications/seeker.desktop usr/share/icons/hicolor/scalable/apps/seeker.svg \
         usr/share/icons/hicolor/48x48/apps/seeker.png usr/share/metainfo/io.github.seeker.Seeker.metainfo.xml \
         usr/share/seeker/scenarios/env1.json usr/share/seeker/scenarios/env3-targets-12.json; do
  [ -e "$stage/$f" ] || { echo "FAIL: $f is not in the package"; exit 1; }
done
help=$("$stage/usr/bin/seeker-cli" --help)
grep -q "scenario validate" <<<"$help"
grep -q "seeker-cli" <<<"$("$stage/usr/bin/seeker-cli" --version)"
# The installed CLI finds the installed scenarios, and evaluates from them.
out=$("$stage/usr/bin/seeker-cli" evaluate "$stage/usr/share/seeker/scenarios/env1.json" --episodes 3 --no-store --json)
grep -q '"success_rate": 100.0' <<<"$out"
grep -q "visited 3/3" <<<"$(env -u SEEKER_SCENARIO_DIR "$stage/usr/bin/seeker-cli" demo -o "$stage/demo.svg")"
grep -q "seeker" <<<"$(QT_QPA_PLATFORM=offscreen "$stage/usr/bin/seeker" --version)"
# The Python module in Debian's dist-packages: imported from there, it flies an installed scenario.
ls "$stage"/usr/lib/python3/dist-packages/seeker/_seeker*.so >/dev/null || { echo "FAIL: the Python module is not in the package"; exit 1; }
for dep in python3 python3-numpy; do
  grep -q "Depends:.*$dep" <<<"$info" || { echo "FAIL: the package does not depend on $dep"; exit 1; }
done
py=$(cd "$stage" && PYTHONPATH="$stage/usr/lib/python3/dist-packages" /usr/bin/python3 -c "
import seeker
env = seeker.SearchEnv('$stage/usr/share/seeker/scenarios/search1.json', seed=1)
obs, info = env.reset()
print(seeker.__file__, obs.shape, env.step(env.action_space.sample())[4]['t'])")
grep -q "^$stage/usr/lib/python3/dist-packages/seeker/__init__.py (578,) 1$" <<<"$py" || { echo "FAIL: import seeker from the package: $py"; exit 1; }
echo "1 passed, 0 failed"
