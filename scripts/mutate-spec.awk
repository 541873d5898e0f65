# Writes a mutated copy of a spec (the input file) to stdout: 1 to 3 edits
# chosen by a seeded generator, so the same seed always gives the same spec
# (with the same awk). Used by scripts/mutate-check.sh.
#   awk -v seed=N -f scripts/mutate-spec.awk SPEC > mutated.toml
# The edits are those a careless or hostile user makes: numbers replaced by
# extreme values, names swapped or mistyped, operators and calls inserted into
# expressions, expressions wrapped in powers and exponentials, lines deleted,
# duplicated or swapped, brackets and quotes broken, bytes changed.

function rnd(n) { return int(rand() * n) }

# The position and length of the k-th match of `re` in `s` (RSTART/RLENGTH
# style, in globals at/len); the number of matches if k is past the end.
function nth_match(s, re, k,    count, offset, rest) {
  count = 0; offset = 0; rest = s
  while (match(rest, re)) {
    count++
    if (count == k) { at = offset + RSTART; len = RLENGTH; return count }
    offset += RSTART + RLENGTH - 1
    rest = substr(rest, RSTART + RLENGTH)
    if (RLENGTH == 0) break
  }
  at = 0; len = 0
  return count
}

function count_matches(s, re) { return nth_match(s, re, 1000000) }

# Replaces a random match of `re` in line i by `text`; 0 when nothing matched.
function replace_random(i, re, text,    n) {
  n = count_matches(lines[i], re)
  if (n == 0) return 0
  nth_match(lines[i], re, 1 + rnd(n))
  lines[i] = substr(lines[i], 1, at - 1) text substr(lines[i], at + len)
  return 1
}

# A line holding a quoted string (most are expressions), or 0.
function string_line(    tries, i) {
  for (tries = 0; tries < 50; tries++) {
    i = 1 + rnd(nlines)
    if (lines[i] ~ /"[^"]*"/ && lines[i] !~ /^[ \t]*#/) return i
  }
  return 0
}

# The opening quote and the text of a random quoted string of line i, in
# globals qat (index of the first character inside) and qtext.
function pick_string(i,    n) {
  n = count_matches(lines[i], "\"[^\"]*\"")
  nth_match(lines[i], "\"[^\"]*\"", 1 + rnd(n))
  qat = at + 1; qlen = len - 2; qtext = substr(lines[i], qat, qlen)
}

function set_string(i, text) {
  lines[i] = substr(lines[i], 1, qat - 1) text substr(lines[i], qat + qlen)
}

# The wrapper with every X replaced by the expression (no regex, so any
# character of the expression is kept as it is).
function wrap(w, x,    out, p) {
  out = ""
  while ((p = index(w, "X")) > 0) { out = out substr(w, 1, p - 1) x; w = substr(w, p + 1) }
  return out w
}

function mutate(    op, i, j, t, pos, n) {
  op = rnd(16)
  if (op == 0) {                     # a number becomes an extreme value
    i = 1 + rnd(nlines)
    replace_random(i, "[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?", extreme[1 + rnd(nextreme)])
  } else if (op == 1) {              # a name becomes another name of the spec
    i = 1 + rnd(nlines)
    replace_random(i, "[A-Za-z_][A-Za-z0-9_]*", names[1 + rnd(nnames)])
  } else if (op == 2) {              # a name is mistyped
    i = 1 + rnd(nlines)
    n = count_matches(lines[i], "[A-Za-z_][A-Za-z0-9_]*")
    if (n > 0) {
      nth_match(lines[i], "[A-Za-z_][A-Za-z0-9_]*", 1 + rnd(n))
      t = substr(lines[i], at, len)
      pos = 1 + rnd(length(t))
      t = substr(t, 1, pos - 1) substr("abcdefghijklmnopqrstuvwxyz_0123456789", 1 + rnd(37), 1) substr(t, pos + 1)
      lines[i] = substr(lines[i], 1, at - 1) t substr(lines[i], at + len)
    }
  } else if (op == 3 || op == 4) {   # a fragment inserted into an expression
    if ((i = string_line())) {
      pick_string(i)
      pos = rnd(length(qtext) + 1)
      set_string(i, substr(qtext, 1, pos) fragment[1 + rnd(nfragment)] substr(qtext, pos + 1))
    }
  } else if (op == 5 || op == 6) {   # an expression wrapped
    if ((i = string_line())) {
      pick_string(i)
      set_string(i, wrap(wrapper[1 + rnd(nwrapper)], qtext))
    }
  } else if (op == 7) {              # an expression replaced by another of the spec
    if ((i = string_line()) && (j = string_line())) {
      pick_string(j); t = qtext
      pick_string(i); set_string(i, t)
    }
  } else if (op == 8) {              # a line deleted
    i = 1 + rnd(nlines)
    for (j = i; j < nlines; j++) lines[j] = lines[j + 1]
    if (nlines > 1) nlines--
  } else if (op == 9) {              # a line duplicated
    i = 1 + rnd(nlines)
    for (j = nlines + 1; j > i; j--) lines[j] = lines[j - 1]
    nlines++
  } else if (op == 10) {             # two lines swapped
    i = 1 + rnd(nlines); j = 1 + rnd(nlines)
    t = lines[i]; lines[i] = lines[j]; lines[j] = t
  } else if (op == 11) {             # a bracket, quote, comma or equals sign removed or doubled
    i = 1 + rnd(nlines)
    n = count_matches(lines[i], "[][\"=,{}]")
    if (n > 0) {
      nth_match(lines[i], "[][\"=,{}]", 1 + rnd(n))
      t = rnd(2) ? "" : substr(lines[i], at, 1) substr(lines[i], at, 1)
      lines[i] = substr(lines[i], 1, at - 1) t substr(lines[i], at + 1)
    }
  } else if (op == 12) {             # a byte changed to an arbitrary one
    i = 1 + rnd(nlines)
    if (length(lines[i]) > 0) {
      pos = 1 + rnd(length(lines[i]))
      lines[i] = substr(lines[i], 1, pos - 1) sprintf("%c", 1 + rnd(255)) substr(lines[i], pos + 1)
    }
  } else if (op == 13) {             # the file cut short
    nlines = 1 + rnd(nlines)
    if (length(lines[nlines]) > 0) lines[nlines] = substr(lines[nlines], 1, rnd(length(lines[nlines])))
  } else if (op == 14) {             # an array entry removed (a matrix loses a cell)
    i = 1 + rnd(nlines)
    replace_random(i, "\"[^\"]*\",[ ]*", "")
  } else {                           # a sign flipped or an operator changed
    i = 1 + rnd(nlines)
    replace_random(i, "[-+*/^]", operator[1 + rnd(noperator)])
  }
}

BEGIN {
  nextreme = split("0 -0 1 -1 0.0 1e308 -1e308 1e-308 5e-324 1e400 nan inf -inf " \
                   "10000000000 99999999999999999999 3 2.5 -7 1e6 0x10 1_000", extreme, " ")
  nfragment = split("^ ( ) /0 * + - ^1000 ^0.5 ^-1 sqrt( exp( log( sin( atan2( abs( " \
                    "/ q1 q2 , . pi I Digits 1e400 ^^ ** \\ ' \" ` $(id) ; # % ((( )))", fragment, " ")
  nwrapper = split("(X)^2|(X)^99|(X)^(1/3)|exp(X)|exp(exp(X))|log(X)|1/(X)|sqrt(X)|" \
                   "(X)/(X-X)|sin(X)*cos(X)|(X)*(X)*(X)*(X)|X+X|tan(X)|(X)^(X)|abs(X)|X==X",
                   wrapper, "|")
  noperator = split("+ - * / ^ ** //", operator, " ")
  srand(seed)
}

{ lines[++nlines] = $0 }

END {
  for (i = 1; i <= nlines; i++) {
    s = lines[i]
    while (match(s, /[A-Za-z_][A-Za-z0-9_]*/)) {
      t = substr(s, RSTART, RLENGTH)
      if (!(t in seen)) { seen[t] = 1; names[++nnames] = t }
      s = substr(s, RSTART + RLENGTH)
    }
  }
  if (nnames == 0) names[++nnames] = "q1"
  edits = 1 + rnd(3)
  for (e = 0; e < edits; e++) mutate()
  for (i = 1; i <= nlines; i++) print lines[i]
}
