#!/bin/sh
# validate_xml.sh CONFIGURED_SCHEMA_DIR SCHEMA FILE...: xmllint FILE... against SCHEMA under the
# schema folder. The folder is the environment variable DUALCAP_SCHEMA_DIR, else the configured
# one; with neither the test exits 77, which CTest reports as skipped (SKIP_RETURN_CODE).
configured=$1; schema=$2; shift 2
dir=${DUALCAP_SCHEMA_DIR:-$configured}
if [ -z "$dir" ]; then
  echo "skipped: no XML schemas; set DUALCAP_SCHEMA_DIR (environment or CMake cache) to a folder with fmi2/ and ssp1/"
  exit 77
fi
[ -f "$dir/$schema" ] || { echo "DUALCAP_SCHEMA_DIR=$dir has no $schema" >&2; exit 1; }
command -v xmllint >/dev/null || { echo "xmllint not found (Debian package libxml2-utils)" >&2; exit 1; }
exec xmllint --noout --schema "$dir/$schema" "$@"
