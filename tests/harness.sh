# Shared by the shell tests (sourced): a scratch folder removed at exit, pass/fail counting, and the
# summary line and exit status at the end (finish).
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fails=0; passes=0
ok()  { passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
finish() { echo "$passes passed, $fails failed"; [ $fails -eq 0 ]; }
