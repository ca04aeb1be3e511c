# require_tools.sh - sourced by the scripts that build or run the port's
# images: require_tools TOOL... exits 77 (ctest: skipped) naming the first
# tool not on PATH, and the Debian packages that bring them.
require_tools() {
  local tool
  for tool in "$@"; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      echo "SKIPPED: $tool not found (Debian packages gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm; scripts/nsnt.sh setup installs them)"
      exit 77
    fi
  done
}
