#!/usr/bin/env bash
# Copies the first-turn prompts of an `ails evolve` archive and the answers the LLM gave to them into
# a folder of test data (tests/evolve/llm_answers/): one request and one answer file per prompt, and
# answers.tsv with each answer's operator and whether it checked when it was recorded.
# Usage: scripts/record-llm-answers.sh ARCHIVE.sqlite OUT_DIR
set -euo pipefail
if [[ $# -ne 2 || ! -f $1 ]]; then
  echo "usage: $0 ARCHIVE.sqlite OUT_DIR" >&2
  exit 2
fi
archive=$1
out=$2
mkdir -p "$out"
query() { sqlite3 -readonly -batch -noheader "$archive" "$@"; }
rows=$(query -separator $'\t' "
  SELECT l.id, l.generation, l.slot, c.operator, CASE WHEN c.status = 'invalid' THEN 'rejected' ELSE 'checks' END
  FROM llm_calls l JOIN candidates c ON c.generation = l.generation AND c.slot = l.slot
  WHERE l.purpose = 'generate' AND l.turn = 0 AND l.error = '' ORDER BY l.generation, l.slot")
printf 'case\toperator\tgeneration\tslot\tresult\n' > "$out/answers.tsv"
while IFS=$'\t' read -r id generation slot operator result; do
  name=$(printf 'g%d-s%d-%s' "$generation" "$slot" "$operator")
  query "SELECT request FROM llm_calls WHERE id = $id" > "$out/$name.request.json"
  query "SELECT answer FROM llm_calls WHERE id = $id" > "$out/$name.answer.md"
  printf '%s\t%s\t%s\t%s\t%s\n' "$name" "$operator" "$generation" "$slot" "$result" >> "$out/answers.tsv"
done <<< "$rows"
echo "$(($(wc -l < "$out/answers.tsv") - 1)) answers in $out"
