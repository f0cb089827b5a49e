"""Words: the grammatical vocabulary (no domain words), tokens, a crude singular, a phonetic key, fuzzy word
similarity, and the words task ranking compares (``overlap_words``)."""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Set as AbstractSet
from functools import lru_cache

GLUE = {"a", "an", "the", "and", "with", "of", "on", "in", "or", "my", "me", "to", "for", "some", "your"}
ARTICLES = {"a", "an", "some", "any", "another"}  # "a kite (please)": a thing asked for; "my stomach" is none
DETERMINERS = {"a", "an", "the", "some", "any", "my", "our", "your", "this", "that", "these", "those", "more"}
FILLER = {
    "please", "pls", "plz", "thanks", "thank", "thx", "cheers", "hi", "hello", "hey", "ok", "okay", "so", "well",
    "um", "uhm", "uh", "er", "erm", "hmm", "hm", "mm", "mmm", "oh", "ah", "yes", "yeah", "yep", "sure", "right", "now", "today",
    "tonight", "then", "also", "too", "again", "just", "really", "actually", "though", "maybe", "perhaps", "quickly", "soon",
    "kindly", "i", "you", "we", "it", "its", "them", "they", "me", "us", "myself", "can", "could", "would", "will", "shall",
    "should", "may", "might", "do", "does", "be", "is", "am", "are", "was", "been", "have", "has", "had", "get",
    "got", "give", "make", "want", "like", "love", "need", "fancy", "prefer", "wish", "take", "order", "go",
    "going", "let", "think", "great", "good", "nice", "lovely", "perfect", "fine", "wonderful", "awesome",
    "tasty", "delicious", "quick", "mood", "feel", "feeling", "for", "to", "of", "in", "on", "at", "by", "from",
    "there", "here", "one", "ones", "up", "top", "side", "added", "well", "as", "bit", "little", "portion",
    "serving", "piece", "lot", "lots", "time", "kind", "if", "mind", "much", "very", "robot", "exactly",
    "fetch", "bring", "prepare", "grab", "ready", "whenever", "possible", "once", "amount", "quantity",
    "helping", "better", "best", "rather", "instead",
} | DETERMINERS
# Words that count an item in its own units ("two slices of cake", "three scoops of ice cream"), read as filler
# (stemmed) unless the domain names them as an item.
MEASURES = {"slice", "portion", "serving", "piece", "helping", "strip", "scoop", "wedge", "cube", "fillet", "spoon",
            "spoonful", "teaspoon", "tablespoon", "pump", "splash", "dash", "pinch", "handful", "dollop", "knob"}
# Nouns a count may stand before to count what follows "of" in these units ("two slices of ham", "three
# glasses of lemonade", "a couple of shots of vanilla"): the count is of that item, never of the task (read only
# before "of", so "a cup" or "two shots" alone keep whatever else they name in a domain).
# A measure of no set size ("a drop of", "two drizzles of") is none: it names the item (``labels._measured``).
COUNT_UNITS = MEASURES | {"cup", "glass", "shot", "round", "bowl", "dish", "mug", "rasher", "bottle", "jar",
                          "sachet", "bag", "pack", "packet", "sheet", "stick", "bunch", "clove", "sprig", "dose",
                          "tray", "basket", "pile", "stack"}
# Fractions of a count ("half a cup of X", "one and a half X"): an amount no count of the catalogue says, so
# grounding names the thing and is unsure how much (never a scaling of the whole task).
FRACTIONS = {"half": 0.5, "quarter": 0.25}
# Counts that say no number ("a few slices", "several kites"): how many is left to ask, never guessed (a
# few may be two or five), and the word is no thing asked for.
VAGUE_COUNTS = {"few", "several", "numerous"}
# Units a number may measure in rather than count ("100 bar", "ten minutes"); a domain adds its parameters' own.
MEASURE_UNITS = {"second", "sec", "minute", "min", "hour", "degree", "percent", "bar", "psi", "metre", "meter",
                 "centimetre", "centimeter", "cm", "mm", "kilogram", "kg", "gram", "litre", "liter", "ml", "watt",
                 "volt", "celsius", "fahrenheit", "rpm", "mph", "kph"}
REQUEST_VERBS = {"make", "want", "have", "get", "give", "bring", "fetch", "prepare", "do", "fix", "order", "take",
                 "need", "grab", "fancy"}
DOING_VERBS = {"make", "bring", "fetch", "prepare", "do", "fix", "get", "grab", "take"}
WH = {"what", "which", "how", "why", "when", "where", "who", "whose"}
AUX_QUESTION = {"do", "does", "did", "is", "are", "was", "were", "has", "have", "am"}
NEGATIONS = {"not", "never", "nothing", "none", "cancel", "stop", "nevermind", "nope"}
TALK = {"tell", "say", "sing", "explain", "show", "teach", "remind", "ask", "talk", "speak", "describe", "chat",
        "joke", "weather", "story",
        # words about the conversation itself ("what are my options?"), not things asked for
        "option", "options", "choice", "choices", "alternative", "alternatives"}
VAGUE = {"something", "anything", "whatever", "everything", "stuff", "thing", "things", "surprise", "usual",
         "recommend", "suggest", "best", "favourite", "favorite", "else", "somewhat", "sort", "whichever",
         "deal", "attention"}  # "deal with the X", "the X needs some attention": do something about it
HELPING = {"out", "with", "around"}  # "help out", "help with the dishes": a wish for help in general


def is_vague(toks: list[str], k: int) -> bool:
    """Whether the word at ``k`` makes a request vague: a word of ``VAGUE``, or "help" asking for help in
    general ("could you help out?", "help me with the dishes"; not "help me fold the laundry")."""
    if toks[k] != "help":
        return toks[k] in VAGUE
    rest = [w for w in toks[k + 1:k + 3] if w not in ("me", "us")]
    return not rest or rest[0] in HELPING | PUNCT


# Adjectives that describe a thing rather than name another one ("green pears" may be the pears there are,
# or a kind the domain lacks): before a known item they make grounding unsure, never decline.
DESCRIPTIVE = {"red", "green", "yellow", "orange", "brown", "white", "black", "purple", "pink", "golden", "ripe",
               "unripe", "overripe", "large", "big", "small", "tiny", "huge", "thick", "thin", "organic", "local",
               "juicy", "proper", "normal", "regular", "ordinary", "real"}
# Words before a task name that ask for it as it is ("a regular one", "the usual, please").
AS_IS = {"regular", "normal", "usual", "standard", "ordinary", "classic", "original", "same"}
ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
            "eighth": 8, "ninth": 9, "tenth": 10, "last": -1, "latter": -1, "former": 1}
UNITS = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
         "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"]
NUMBERS = {w: n for n, w in enumerate(UNITS)} | {"thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
                                                 "seventy": 70, "eighty": 80, "ninety": 90, "dozen": 12,
                                                 "couple": 2, "pair": 2}
MULTIPLIERS = {"hundred": 100, "thousand": 1000}
# Edit words, longest first; the value is the operation (see _apply).
OPS = {("with", "out"): "remove", ("heavy", "on"): "more", ("loads", "of"): "more", ("lots", "of"): "more",
       ("hold", "the"): "remove", ("leave", "out"): "remove", ("leave", "off"): "remove", ("leave", "the"): "remove",
       ("instead", "of"): "instead",
       ("rather", "than"): "instead", ("twice", "the"): "double", ("half", "the"): "half",
       ("topped", "with"): "add", ("without",): "remove", ("no",): "remove", ("hold",): "remove",
       ("minus",): "remove", ("skip",): "remove", ("except",): "remove", ("with",): "add", ("add",): "add",
       ("plus",): "add", ("extra",): "more", ("more",): "more", ("double",): "double", ("twice",): "double",
       ("triple",): "triple", ("half",): "half", ("swap",): "swap", ("replace",): "swap", ("change",): "swap",
       ("exchange",): "swap", ("substitute",): "substitute", ("plain",): "plain", ("only",): "only",
       ("just",): "only"}
EXPLICIT_ADD = {"add", "plus", "topped"}  # edit words saying an item goes on top of what is there
FACTORS = {"double": 2.0, "triple": 3.0, "half": 0.5, "more": 2.0}
SWAP_LINKS = {"for", "with", "to", "by", "into"}
SUBJECTS = {"you", "we", "i", "it", "there", "the", "a", "an", "any", "this", "that", "they", "he", "she"}
# Words of conversation around a request (greetings, politeness, time of day, how one feels): never a part of
# what is asked for, so a request that only adds these to a task's name still names just that task.
CHATTER = {"morning", "afternoon", "evening", "night", "tonight", "today", "yesterday", "lunch",
           "dinner", "hello", "hiya", "howdy", "thanks", "thank", "cheers", "ta", "sorry", "excuse", "pardon",
           "por", "favor", "gracias", "merci", "danke", "bitte", "grazie", "prego", "hungry", "starving",
           "famished", "peckish", "thirsty", "tired", "absolutely", "totally", "really", "honestly", "lovely",
           "sounds", "sound", "mate", "love", "dear", "buddy", "friend"}
# Social words: a message of these (and of filler words and the robot's name) alone asks for nothing.
SOCIAL = {"thanks": {"thanks", "thank", "cheers", "ta", "thx", "appreciate", "appreciated", "grateful"},
          "bye": {"bye", "goodbye", "farewell", "goodnight", "later"},
          "greeting": {"hello", "hi", "hey", "hiya", "howdy", "greetings", "morning", "afternoon", "evening"},
          # an answer when nothing was asked (after a decline, say): it asks for nothing either
          "no": {"no", "nope", "nah"}, "okay": {"ok", "okay", "alright", "fine"}}
SOCIAL_COMPANY = {"see", "soon", "all", "everything", "nice", "day", "night", "dear", "mate", "friend", "buddy",
                  "lot", "ever", "again", "yet"}  # words that go with them ("that's all, see you soon")
PUNCT = {",", ".", "?", "!", ";", ":"}
LOCATING = {"from", "in", "at", "inside", "near", "by"}  # "the blanket from the lounge": where, not what
HARD_STOPS = {".", "?", "!", ";"}
_CONTRACTIONS = ((r"\bcan't\b", "can not"), (r"\bwon't\b", "will not"), (r"n't\b", " not"), (r"'d\b", " would"),
                 (r"'ll\b", " will"), (r"'m\b", " am"), (r"'re\b", " are"), (r"'ve\b", " have"),
                 (r"\b(it|that|there|here|what|where|who|how|he|she)'s\b", r"\1 is"), (r"'s\b", ""))
_TOKEN = re.compile(r"[a-z]+|\d+(?:\.\d+)?(?:st|nd|rd|th)?|[,.;:!?]")
STRONG = 0.8


def tokenize(text: str) -> list[str]:
    """Lower-case words, numbers and sentence punctuation; accents, hyphens and ``&`` normalised."""
    text = unicodedata.normalize("NFKD", str(text)).encode("ascii", "ignore").decode().lower()
    text = text.replace("&", " and ").replace("\u2019", "'")
    for pattern, replacement in _CONTRACTIONS:
        text = re.sub(pattern, replacement, text)
    return _TOKEN.findall(text)


def verb_base(word: str, verbs: AbstractSet[str]) -> str | None:
    """The verb of ``verbs`` that ``word`` inflects ("making" -> make, "stopping" -> stop, "brings" -> bring)."""
    if word in verbs:
        return word
    roots: list[str] = []
    if word.endswith("ing") and len(word) > 5:
        root = word[:-3]
        roots = [root, root + "e", root[:-1] if len(root) > 2 and root[-1] == root[-2] else root]
    elif word.endswith("s") and len(word) > 3:
        roots = [word[:-1], word[:-2] if word.endswith("es") else word[:-1]]
    return next((r for r in roots if r in verbs), None)


def stem(word: str) -> str:
    """A crude singular: ``parties`` -> ``party``, ``boxes`` -> ``box``, ``glasses`` -> ``glass``."""
    if len(word) > 3 and word.isalpha() and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        word = word[:-2] if word.endswith(("oes", "ches", "shes", "xes", "sses", "zes")) else word[:-1]
    return word[:-2] + "y" if word.endswith("ie") and len(word) > 3 else word


_ALNUM = re.compile(r"[a-z0-9]+")


def overlap_words(text: str) -> set[str]:
    """The words two texts are compared by when ranking tasks for a request (``engine.runtime.retrieval``): lower-case
    letters and digits, longer than two characters, trailing ``s`` stripped (cruder than ``stem``)."""
    return {w.rstrip("s") for w in _ALNUM.findall(text.lower()) if len(w) > 2}


_SOUNDS = ((r"ph", "f"), (r"sch", "sk"), (r"[cs]h", "X"), (r"th", "0"), (r"wh", "w"), (r"gh", ""), (r"ck", "k"),
           (r"cc(?=[eiy])", "ks"), (r"c(?=[eiy])", "s"), (r"qu?", "k"), (r"c", "k"), (r"x", "ks"), (r"dg", "j"),
           (r"z", "s"), (r"v", "f"), (r"b", "p"), (r"d", "t"), (r"g", "k"))


@lru_cache(maxsize=None)
def sound(word: str) -> str:
    """A rough phonetic key (consonant skeleton), for speech-to-text slips (``danger`` ~ ``ginger``)."""
    for pattern, replacement in _SOUNDS:
        word = re.sub(pattern, replacement, word)
    if not word:
        return ""
    head = "A" if word[0] in "aeiouy" else word[0]
    body = re.sub(r"[aeiouyhw]", "", word[1:])
    return re.sub(r"(.)\1+", r"\1", (head + body).upper())


def distance(a: str, b: str) -> int:
    """Edit distance with adjacent transpositions (optimal string alignment)."""
    prev2, prev = None, list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        row = [i]
        for j, cb in enumerate(b, 1):
            row.append(min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (ca != cb)))
            if prev2 is not None and i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                row[j] = min(row[j], prev2[j - 2] + 1)
        prev2, prev = prev, row
    return prev[-1]


@lru_cache(maxsize=1 << 16)
def similarity(said: str, known: str) -> float:
    """How well a (stemmed) word the user said matches a known word: 1 exact, 0.8-0.9 a likely slip, else 0."""
    if said == known:
        return 1.0
    if not (said.isalpha() and known.isalpha()) or said in FILLER or said in NUMBERS or said in OPS_WORDS:
        return 0.0
    longest = max(len(said), len(known))
    if said[0] == known[0]:
        if longest <= 3:
            return 0.8 if known.startswith(said) and len(said) == longest - 1 >= 2 else 0.0
        steps = distance(said, known)
        if longest <= 4 and len(said) == len(known) and sound(said) != sound(known):
            steps = 9  # one letter of a short word changed, and it sounds different: another word ("wife")
        if steps <= (1 if longest <= 7 else 2):
            return 1.0 - 0.1 * steps
    if min(len(said), len(known)) >= 5 and len(sound(known)) >= 4 and sound(said) == sound(known):
        return 0.85
    return 0.0


OPS_WORDS = {w for key in OPS for w in key if w not in ("the", "of", "than", "out", "on")} | {"times"}
