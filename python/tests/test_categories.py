"""Categories from tables and files, and the searches, against the command-line program."""

import json

import pytest

import catcheck
from catcheck import Category

TABLES = "tests/data/tables.txt"


def lines(path):
    return [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]


def test_from_table_reads_the_smallcategories_format(root):
    c = Category.from_table([[0, 2], [2, 1]])
    assert (c.kind, c.n_objects, c.n_arrows) == ("explicit", 2, 2)
    assert c.table() == [[0, 2], [2, 1]]
    assert c.to_line() == "[[0, 2], [2, 1]]"
    # `n` may also be written None or "n".
    assert Category.from_table([[0, None], ["n", 1]]).table() == [[0, 2], [2, 1]]
    assert Category.from_table([]).n_objects == 0


@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_lexmin_form_is_the_database_line(root, k):
    # Every line of the SmallCategories database with n <= 4 arrows is read as a category, and
    # its lexicographically least form is the line itself.
    for n in range(k, 5):
        for line in lines(root / f"tests/data/smallcats/cats{n}-{k}.txt"):
            c = Category.from_table(json.loads(line))
            assert c.n_objects == k
            assert catcheck.canon(c, lexmin=True).to_line() == line


def test_invalid_table_lists_the_violations_of_check(cli, root):
    line = lines(root / TABLES)[3]  # not associative
    with pytest.raises(catcheck.InvalidCategory) as e:
        Category.from_table(json.loads(line))
    verdicts = [json.loads(l) for l in cli.run("check", "--format", "table", TABLES, "--json",
                                                ok=(1,)).stdout.splitlines()]
    bad = [v for v in verdicts if not v["valid"]][0]
    assert e.value.violations == [x["message"] for x in bad["errors"]]
    assert [x["kind"] for x in e.value.counterexamples] == [x["kind"] for x in bad["errors"]]
    assert isinstance(e.value, catcheck.CatcheckError) and isinstance(e.value, ValueError)
    assert "INVALID" in str(e.value)


def test_a_table_that_is_not_a_category_structure_is_invalid():
    with pytest.raises(catcheck.InvalidCategory) as e:
        Category.from_table([[0, 0], [0, 0]])
    assert e.value.violations == [
        "arrow 0 has 0 identities e with 0∘e = 0 (expected exactly one, its domain)"]
    assert e.value.counterexamples[0]["kind"] == "structure"


@pytest.mark.parametrize("rows, exc, text", [
    ([[0, 1], [1, 1], [0, 0]], catcheck.CatcheckError, "row 0: expected 3 entries"),
    ([[0, 5]], catcheck.CatcheckError, "expected 1 entries"),
    ([[7]], catcheck.CatcheckError, "row 0, column 0: expected an arrow index 0..=1, found 7"),
    ([[-1]], catcheck.CatcheckError, "found -1"),
    ([[0.5]], TypeError, "rows[0][0]"),
    ([[True]], TypeError, "bool"),
    ([["x"]], TypeError, "rows[0][0]"),
    (["ab"], TypeError, "rows[0]"),
    (5, TypeError, "rows"),
    ([[2 ** 80]], TypeError, "rows[0][0]"),
])
def test_malformed_tables_raise_python_errors(rows, exc, text):
    with pytest.raises(exc, match=__import__("re").escape(text)):
        Category.from_table(rows)


def test_from_file_theory_and_table(cli, root):
    z3 = Category.from_file(root / "theories/group_z3.json")
    assert z3.label.endswith("group_z3.json#Z3") and z3.n_arrows == 3
    d = Category.from_file(root / "theories/poset_divisors12.json", "divisors12")
    assert d.kind == "thin" and d.n_objects == 6
    t = Category.from_file(root / TABLES, 5, format="table")
    assert t.label.endswith("tables.txt:5") and t.table() == [[0, 3, 3], [3, 1, 2], [2, 3, 3]]
    with pytest.raises(catcheck.InvalidCategory) as e:
        Category.from_file(root / TABLES, 9, format="table")
    assert all(v.endswith("[line 9]") for v in e.value.violations)


@pytest.mark.parametrize("name", ["not_associative", "missing_composite", "wrong_hom_set",
                                  "identity_not_unit"])
def test_invalid_theory_entry_lists_the_lines_check_prints(cli, root, name):
    path = f"theories/invalid/{name}.json"
    printed = cli.run("check", path, ok=(1,)).stdout.splitlines()
    with pytest.raises(catcheck.InvalidCategory) as e:
        Category.from_file(root / path)
    # `check` prints each counterexample as "  - message [at]".
    listed = [l[4:] for l in printed if l.startswith("  - ")]
    assert e.value.violations and e.value.violations == listed[:len(e.value.violations)]


def test_reading_errors_have_the_messages_of_the_cli(cli, root, monkeypatch):
    monkeypatch.chdir(root)  # the same relative paths as the CLI's
    msg = cli.error("iso", "no/such.json", "no/such.json")
    with pytest.raises(catcheck.CatcheckError) as e:
        Category.from_file("no/such.json")
    assert str(e.value) == msg
    msg = cli.error("iso", "theories/search.json", "theories/search.json")
    with pytest.raises(catcheck.CatcheckError) as e:
        Category.from_file("theories/search.json")
    assert str(e.value) == msg
    with pytest.raises(ValueError, match="format"):
        Category.from_file("theories/search.json", format="xml")


CASES = [("theories/search.json#Z6", "theories/search.json#Z2xZ3"),
         ("theories/group_z3.json", "theories/group_z3.json"),
         ("theories/search.json#Z6", "theories/group_z3.json"),
         ("theories/iso_objects.json#twins", "theories/iso_objects.json#arrow"),
         ("theories/search.json#Chain2", "theories/search.json#Arrow")]


def cat(root, spec):
    f, _, name = spec.partition("#")
    return Category.from_file(root / f, name or None)


def test_the_specs_exist(root):
    for a, b in CASES:
        cat(root, a), cat(root, b)


@pytest.mark.parametrize("a, b", CASES)
def test_searches_agree_with_the_cli(cli, root, a, b):
    ca, cb = cat(root, a), cat(root, b)
    want = cli.json("functors", a, b, "--count")
    assert catcheck.count_functors(ca, cb) == int(want["count"])
    first = cli.json("functors", a, b)
    assert catcheck.find_functor(ca, cb) == first.get("functor")
    iso = cli.json("iso", a, b)
    assert catcheck.is_isomorphic(ca, cb) is iso["isomorphic"]
    eq = cli.json("equivalence", a, b)
    got = catcheck.equivalence(ca, cb)
    for k in ["equivalent", "isomorphic", "reason", "isomorphic_reason", "witness",
              "isomorphism"]:
        assert got.get(k) == eq.get(k), k
    assert isinstance(got["equivalent"], bool) and isinstance(got["isomorphic"], bool)
    sk = cli.json("skeleton", a, ok=(0,))
    s = catcheck.skeleton(ca)
    assert (s.n_objects, str(s.n_arrows)) == (sk["skeleton"]["objects"], sk["skeleton"]["arrows"])


def test_canon_is_the_cli_canonical_table(cli, root):
    for k in [3, 5, 7]:
        want = cli.run("canon", "--format", "table", f"{TABLES}:{k}").stdout.splitlines()[0]
        c = Category.from_file(root / TABLES, k, format="table")
        assert catcheck.canon(c).to_line() == want
        lex = cli.run("canon", "--lexmin", "--format", "table", f"{TABLES}:{k}").stdout
        assert catcheck.canon(c, lexmin=True).to_line() == lex.splitlines()[0]
    # Isomorphic categories, equal canonical forms.
    a, b = cat(root, CASES[0][0]), cat(root, CASES[0][1])
    assert catcheck.canon(a).table() == catcheck.canon(b).table()


def test_thin_categories(cli, root):
    d = Category.from_file(root / "theories/poset_divisors12.json")
    assert catcheck.count_functors(d, d) == int(
        cli.json("functors", "theories/poset_divisors12.json",
                 "theories/poset_divisors12.json", "--count")["count"])
    assert catcheck.is_isomorphic(d, d)
    assert catcheck.skeleton(d).n_objects == 6
    assert len(catcheck.canon(d).table()) == d.n_arrows


def test_a_thin_category_too_large_for_a_table_is_refused_with_its_size(tmp_path):
    # A chain of 1,500 objects: 1,125,750 arrows, above the 1,000,000 arrows of a table. The
    # message is the library's (not the one `functors` gives for a thin and an explicit category).
    n = 1500
    objects = [f"o{i}" for i in range(n)]
    entry = {"kind": "thin", "name": "C", "objects": objects,
             "relation": [[objects[i - 1], objects[i]] for i in range(1, n)]}
    p = tmp_path / "chain.json"
    p.write_text(json.dumps({"catcheck": 1, "entries": [entry]}))
    c = Category.from_file(p)
    assert c.n_arrows == 1125750
    with pytest.raises(catcheck.CatcheckError) as e:
        c.table()
    assert "thin with 1125750 arrows, above the limit of 1000000 arrows for a table" in str(e.value)
    assert "functors between" not in str(e.value)
