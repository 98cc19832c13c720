#!/usr/bin/env bash
# The bash completion of acrl-cli, as acrl-cli reference writes it: valid bash, and it completes
# commands, verbs, options and file values as a user's <TAB> would. Usage: THIS ACRL_CLI WORKDIR
set -u
cli="$1" work="$2"
script="$work/acrl-cli.bash"
mkdir -p "$work"
"$cli" reference --format bash-completion --out "$script" || { echo "reference failed"; exit 1; }
bash -n "$script" || { echo "the completion script is not valid bash"; exit 1; }
failures=0

# completes the words given (the last one is the word under the cursor), from folder $work
complete_words() {
  (cd "$work" && bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1));
    _acrl_cli; printf "%s\n" "${COMPREPLY[@]}"' _ "$script" "$@")
}

expect() {  # expect "WANTED" WORDS...: the completions are exactly WANTED (lines)
  local wanted="$1"
  shift
  local got
  got="$(complete_words "$@")"
  if [[ "$got" != "$wanted" ]]; then
    echo "acrl-cli ${*:2}<TAB>: wanted [$wanted], got [$got]"
    failures=$((failures + 1))
  fi
}

mkdir -p "$work/results" "$work/my folder" && : > "$work/params.json"
expect "sweep" acrl-cli sw
expect "--no-steps" acrl-cli batch --no-
expect "scan" acrl-cli myo s
expect "plan" acrl-cli sweep pl
expect "--scan-seconds" acrl-cli myo record --sc
expect "--study" acrl-cli report --stu
expect "--tasks" acrl-cli sweep run --ta
expect "params.json" acrl-cli batch --params par    # a FILE value: files
expect "results" acrl-cli batch --out res            # a DIR value: folders
expect "my folder" acrl-cli batch --out my          # a name with a space stays whole
expect "" acrl-cli batch --runs 3                    # a number: nothing to offer
expect "principal" acrl-cli batch --emg-reduction p  # one of a few words
expect $'render\nreport\nreference' acrl-cli re  # in the usage's order
expect "" acrl-cli no-such-command --
if [[ $failures -ne 0 ]]; then
  echo "$failures completion(s) wrong"
  exit 1
fi
echo "bash completion: ok"
