#!/usr/bin/env bash
# The .deb installs and runs (docs/install.md): CPack builds it from this build tree, apt-get
# resolves its dependencies on this machine (simulated: nothing is installed), and the package,
# unpacked into a scratch root, carries the desktop files and runs a study from its own path.
# usage: deb_package.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cpack -G DEB -B "$work/out" --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack"; }
deb=$(ls "$work"/out/compensim_*_amd64.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "no .deb was built"

depends=$(dpkg-deb -f "$deb" Depends)
grep -q qttranslations5-l10n <<<"$(dpkg-deb -f "$deb" Recommends)" || fail "Recommends lacks qttranslations5-l10n"
for lib in libqt5widgets5 libqwt-qt5 libvtk9.1-qt libnlopt libgeographiclib; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
done
if command -v apt-get >/dev/null; then
  apt-get install -s -y "$deb" >"$work/apt.log" 2>&1 || { cat "$work/apt.log" >&2; fail "apt-get cannot install $deb"; }
fi

root="$work/root"
dpkg-deb -x "$deb" "$root"
id=io.github.compensim.Compensim
for f in usr/bin/compensim usr/bin/compensim-cli usr/bin/compensim-report \
         usr/share/applications/$id.desktop usr/share/icons/hicolor/scalable/apps/$id.svg \
         usr/share/metainfo/$id.metainfo.xml usr/share/compensim/translations/compensim_uk.qm \
         usr/share/compensim/translations/compensim_ru.qm usr/share/compensim/scenarios/ideal.json \
         usr/share/doc/compensim/README.md usr/share/doc/compensim/copyright \
         usr/share/compensim/magnetic/wmm2025.wmm usr/share/compensim/magnetic/wmm2025.wmm.cof \
         usr/share/compensim/magnetic/README.md; do
  [ -s "$root/$f" ] || fail "the package lacks $f"
done
if command -v appstreamcli >/dev/null; then
  appstreamcli validate --no-net "$root/usr/share/metainfo/$id.metainfo.xml" >"$work/as.log" 2>&1 ||
    { cat "$work/as.log" >&2; fail "AppStream metainfo"; }
fi
grep -q "^Exec=compensim" "$root/usr/share/applications/$id.desktop" || fail "the .desktop entry does not start compensim"

# The installed CLI runs a study, and a shipped scenario file, from the scratch root.
"$root/usr/bin/compensim-cli" run ideal --trials 200 --seed 3 --json "$work/run.json" >/dev/null 2>&1 || fail "run ideal"
grep -q '"trials": 200' "$work/run.json" || fail "run ideal wrote no 200-trial result"
"$root/usr/bin/compensim-cli" run "$root/usr/share/compensim/scenarios/small-object-paper.json" --trials 200 2>/dev/null \
  >/dev/null || fail "run of the installed example scenario"
# The installed CLI takes H and Z from the installed Earth-field model (docs/earth-field.md), and
# from there, not from the source tree it was built from: with the unpacked copy damaged, the
# run fails naming it.
place='{"model": "WMM2025", "lat_deg": 46.49, "lon_deg": 30.74, "height_m": 0, "date": "2026-05-14"}'
env -u COMPENSIM_MAGNETIC_DIR "$root/usr/bin/compensim-cli" run ideal --trials 50 --set "truth.earth_field=$place" \
  --json "$work/wmm.json" >/dev/null 2>&1 || fail "run with truth.earth_field"
grep -q '"earth_field"' "$work/wmm.json" || fail "run with truth.earth_field wrote no earth_field"
truncate -s 1000 "$root/usr/share/compensim/magnetic/wmm2025.wmm.cof"
set +e
env -u COMPENSIM_MAGNETIC_DIR "$root/usr/bin/compensim-cli" run ideal --trials 50 --set "truth.earth_field=$place" \
  >/dev/null 2>"$work/wmm.err"
status=$?
set -e
[ "$status" -eq 1 ] && grep -qF "$root/usr/share/compensim/magnetic/wmm2025.wmm (with wmm2025.wmm.cof) is damaged" "$work/wmm.err" ||
  { cat "$work/wmm.err" >&2; fail "the installed CLI does not read the installed model (exit $status)"; }
# The installed GUI starts (and keeps running until stopped) with no display server.
set +e
QT_QPA_PLATFORM=offscreen HOME="$work" timeout 5 "$root/usr/bin/compensim" >/dev/null 2>&1
status=$?
set -e
[ "$status" -eq 124 ] || fail "the installed GUI exited with $status instead of running"
echo "ok: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
