# rows.awk: results.json (a JSON array of flat objects) -> one tab-separated line per object:
#   test case model code variant metric status value expected tol
# A small JSON tokenizer for POSIX awk (mawk, gawk, busybox). JSON strings cannot hold a raw
# newline, so every token lies on one line. Values that are arrays or objects are skipped.
# Any syntax it cannot read is an error on stderr and exit status 3 (nothing is guessed).
function fail(msg) { printf "rows.awk: %s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"; bad = 1; exit 3 }
function unescape(s,    out, c, i, n) {
  s = substr(s, 2, length(s) - 2)
  if (index(s, "\\") == 0) return s
  out = ""; n = length(s)
  for (i = 1; i <= n; i++) {
    c = substr(s, i, 1)
    if (c != "\\") { out = out c; continue }
    i++; c = substr(s, i, 1)
    if (c == "n" || c == "t" || c == "r" || c == "b" || c == "f") out = out " "
    else if (c == "u") { out = out "\\u" substr(s, i + 1, 4); i += 4 }
    else out = out c                      # \" \\ \/
  }
  return out
}
function clean(s) { gsub(/[\t\r\n]/, " ", s); return s }
function value(tok) {
  if (substr(tok, 1, 1) == "\"") return clean(unescape(tok))
  if (tok == "null") return ""
  return tok
}
function emit() {
  printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", rec["test"], rec["case"], rec["model"], rec["code"], \
    rec["variant"], rec["metric"], rec["status"], rec["value"], rec["expected"], rec["tol"]
  rows++
}
function token(tok,    c) {
  c = substr(tok, 1, 1)
  if (c == "{" || c == "[") {
    if (depth == 0 && c != "[") fail("expected a JSON array at the top")
    if (depth == 1) { if (c != "{") fail("expected an object in the array"); split("", rec); expect = "key" }
    else if (depth == 2) { if (expect != "value") fail("unexpected " c); rec[key] = ""; expect = "comma" }
    depth++; return
  }
  if (c == "}" || c == "]") {
    if (depth == 0) fail("unbalanced " c)
    depth--
    if (depth == 1) { if (c != "}") fail("unbalanced ]"); emit() }
    if (depth == 0) done = 1
    return
  }
  if (depth != 2) return                  # separators of the array; anything inside nested values
  if (c == ":") { if (expect != "colon") fail("unexpected :"); expect = "value"; return }
  if (c == ",") { if (expect != "comma") fail("unexpected ,"); expect = "key"; return }
  if (expect == "key") { if (c != "\"") fail("expected a key"); key = unescape(tok); expect = "colon"; return }
  if (expect == "value") { rec[key] = value(tok); expect = "comma"; return }
  fail("unexpected " tok)
}
BEGIN { depth = 0; rows = 0; done = 0; bad = 0 }
{
  line = $0
  while (length(line) > 0) {
    if (match(line, /^[ \t\r]+/)) { line = substr(line, RLENGTH + 1); continue }
    c = substr(line, 1, 1)
    if (c == "\"") {
      if (!match(line, /^"([^"\\]|\\.)*"/)) fail("unterminated string")
    } else if (index("{}[],:", c) > 0) {
      RLENGTH = 1
    } else if (!match(line, /^[-+0-9.eEa-zA-Z]+/)) {
      fail("unexpected character " c)
    }
    token(substr(line, 1, RLENGTH))
    line = substr(line, RLENGTH + 1)
  }
}
END { if (!bad && !done) { printf "rows.awk: %s: the JSON array is not complete\n", FILENAME > "/dev/stderr"; exit 3 } }
