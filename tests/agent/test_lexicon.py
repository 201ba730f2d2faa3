"""The reasoner's lexicon: normalisation as instructions get it, and a malformed file named."""

import pytest

from artibench.agent.lexicon import LEXICON, correct_spelling, load_lexicon


def test_words_are_lemmatised_except_those_kept_and_ordinals_read_as_words():
    lex = load_lexicon()
    assert lex.words("Opened the Drawers, then the 2nd one!") == ["open", "the", "drawer", ",", "then", "the",
                                                                   "second", "one"]
    assert lex.words("lower the lowest lid") == ["lower", "the", "lowest", "lid"]  # not "low"
    assert lex.words("don't touch the cabinet's door") == ["do", "not", "touch", "the", "cabinet", "door"]
    assert lex.words("it's open, I said") == ["it", "be", "open", ",", "i", "say"]  # a state, not "open it"


def test_a_misspelling_is_put_right_only_when_one_known_word_is_clearly_meant():
    known = frozenset({"drawer", "microwave", "close", "open"})
    assert correct_spelling(["drawr", "mircowave", "kitchen"], known) == ["drawer", "microwave", "kitchen"]
    # under five letters only two neighbouring letters swapped are put back, and only where one word fits
    assert correct_spelling(["opne", "opan", "clsoe"], known) == ["open", "opan", "close"]
    assert correct_spelling(["bca"], frozenset({"cba", "bac"})) == ["bca"]
    # from three letters an inner letter left out is put back too, never the first or last, nor a changed one
    known = frozenset({"apple", "close", "bake", "open", "tool"})
    assert correct_spelling(["aple", "lose", "cake", "opn", "too"], known) == ["apple", "lose", "cake", "open", "too"]
    # a letter typed twice is taken out; neither edit ever makes a function word ("cold" is not "could")
    assert correct_spelling(["lidd", "cold"], frozenset({"lid", "could"})) == ["lid", "cold"]


@pytest.mark.parametrize("edit, error", [
    (lambda t: t.replace("pull: [pull, out, 'off',", "pull: [pull, out, off,"), "must be quoted strings"),
    (lambda t: t.replace("negations:", "negation:"), "'negations' must be a list"),
])
def test_a_malformed_lexicon_is_refused_naming_the_key(tmp_path, edit, error):
    path = tmp_path / "lexicon.yaml"
    path.write_text(edit(LEXICON.read_text()))
    with pytest.raises(ValueError, match=error):
        load_lexicon(path)
