#!/usr/bin/env bash
# Makes the Python package built in BUILD/python (default build/) importable by Debian's /usr/bin/python3
# without PYTHONPATH: writes tiltwing.pth, one line naming that folder, into a site folder the interpreter
# reads at start-up (docs/python.md says why a .pth and not an installed copy). Run by scripts/build.sh.
#   root:      /usr/local/lib/python3.X/dist-packages (Debian's folder for local packages), for everyone;
#   otherwise: sudo -n for the same folder when sudo needs no password, else the user's own site folder.
# Idempotent: the file is only written when its line changes. Never fails the build: when no folder can
# be written it says what to do and exits 0.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
py=/usr/bin/python3
name=tiltwing.pth
if [ ! -d "$build" ]; then
  echo "link-python: no build folder $build (build first: scripts/build.sh); $name not written"
  exit 0
fi
dir="$(cd "$build" && pwd)/python"

if ! ls "$dir"/tiltwing/_tiltwing*.so >/dev/null 2>&1; then
  echo "link-python: no Python package in $dir (not built: see CMake's message); $name not written"
  exit 0
fi
if [ ! -x "$py" ]; then
  echo "link-python: $py not found; $name not written"
  exit 0
fi

# write_pth FOLDER [sudo]: puts the line in FOLDER/tiltwing.pth unless it is there already
write_pth() {
  local folder="$1" sudo="${2:-}" file="$1/$name"
  if [ -f "$file" ] && [ "$(cat "$file")" = "$dir" ]; then
    echo "link-python: $file already names $dir"
    return 0
  fi
  # a temporary file in the same folder, then a rename: an interpreter starting meanwhile reads the old or the new
  if $sudo mkdir -p "$folder" 2>/dev/null &&
     printf '%s\n' "$dir" | $sudo tee "$file.tmp.$$" >/dev/null 2>&1 &&
     $sudo mv -f "$file.tmp.$$" "$file" 2>/dev/null; then
    echo "link-python: wrote $file -> $dir"
    return 0
  fi
  $sudo rm -f "$file.tmp.$$" 2>/dev/null || true
  return 1
}

system="$("$py" -c 'import site; print(site.getsitepackages()[0])')"   # /usr/local/lib/python3.X/dist-packages
if [ "$(id -u)" -eq 0 ]; then
  write_pth "$system" && exit 0
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  write_pth "$system" "sudo -n" && exit 0
else
  user="$("$py" -c 'import site; print(site.getusersitepackages() if site.ENABLE_USER_SITE else "")')"
  if [ -n "$user" ] && write_pth "$user"; then
    echo "link-python: (for this user only; as root or with sudo it goes to $system for everyone)"
    exit 0
  fi
fi
echo "link-python: could not write $name; import tiltwing with PYTHONPATH=$dir, or as root run:"
echo "  echo $dir > $system/$name"
exit 0
