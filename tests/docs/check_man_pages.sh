#!/usr/bin/env bash
# The man pages acrl-cli reference writes format without a warning from man and groff (a '-'
# left unescaped, a line read as a request) and have the sections a man page needs.
# Usage: THIS ACRL_CLI WORKDIR
set -u
cli="$1" work="$2"
mkdir -p "$work"
failures=0
for program in acrl-cli acrl-studio; do
  page="$work/$program.1"
  "$cli" reference --format man --program "$program" --out "$page" || exit 1
  for heading in NAME SYNOPSIS DESCRIPTION OPTIONS '"EXIT STATUS"' FILES '"SEE ALSO"'; do
    grep -qx ".SH $heading" "$page" || { echo "$program.1 has no .SH $heading"; failures=1; }
  done
  # outside comments, every '-' is "\-" (a bare one is a hyphen, not the minus of an option)
  bare="$(grep -v '^\.\\"' "$page" | grep -n '\(^\|[^\\]\)-')"
  [[ -z "$bare" ]] || { echo "$program.1 has an unescaped '-':"; echo "$bare" | head -3; failures=1; }
  warnings="$(groff -man -Tutf8 -ww -z "$page" 2>&1)"
  [[ -z "$warnings" ]] || { echo "groff on $program.1: $warnings"; failures=1; }
  warnings="$(MANWIDTH=80 man -l --warnings=w "$page" 2>&1 >/dev/null)"
  [[ -z "$warnings" ]] || { echo "man on $program.1: $warnings"; failures=1; }
done
[[ $failures -eq 0 ]] && echo "man pages: ok"
exit $failures
