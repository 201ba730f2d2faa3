"""Clauses in the order they are to be done, with what each says beyond its nouns."""

from artibench.agent.language import ClauseReader
from artibench.agent.lexicon import load_lexicon

LEX = load_lexicon()
READ = ClauseReader(LEX)


def clauses(text):
    return READ.read(LEX.words(text))


def test_after_puts_its_clause_first_and_then_keeps_the_order():
    first, second = clauses("close the bottom drawer after opening the top one")
    assert "open" in first.text and "close" in second.text
    a, b, c = clauses("first open the box, then put the apple in it and close it")
    assert a.text == " open the box " and b.pronoun and c.pronoun


def test_negations_states_ordinals_and_purposes_are_read_out_of_the_clause():
    (c,) = clauses("open the drawer that is third from the top")
    assert c.ordinal == (3, "top") and "third" not in c.text and "top" not in c.text
    (c,) = clauses("close whichever drawer is open")
    assert c.state == "open" and c.text == " close drawer "
    left_alone, act = clauses("leave the middle drawer alone and open the top one")
    assert left_alone.negated and not act.negated
    (c,) = clauses("heat the bread in the microwave so it is warm")
    assert c.purpose == "so it be warm" and "warm" not in c.text
    excluded = clauses("open a drawer but not the top one")[1]
    assert excluded.negated and "top" in excluded.text


def test_two_separators_in_a_row_both_split():
    first, second = clauses("open the bottom drawer; after that, close it again")
    assert first.text == " open the bottom drawer " and second.text == " close it " and second.pronoun


def test_a_leading_before_puts_the_clause_after_it_first_and_a_statement_is_marked():
    first, second = clauses("before you open the box, close the drawer")
    assert "close" in first.text and "open" in second.text
    stated, act = clauses("the fridge is open, close it")
    assert stated.described and stated.state == "open" and not act.described
    (c,) = clauses("open the drawer below the top one")
    assert c.relative == (1, "the top one") and "below" not in c.text
