"""English words that a typo reader must not take for a typo ("carrier" is no "carried").

The words of pyspellchecker 0.9.1's English frequency list (frequency 50 or more) that the
prior lexicon does not know and that are one edit from a word :mod:`comres.reasoning.
prior_spelling` may read a typo as: a filler or likelihood word of six letters or more, or a
place noun. Generated once, with ``benchmarks/english_near_words.py``; pyspellchecker is no
dependency of the package.
"""

from __future__ import annotations

__all__ = ["REAL_WORDS"]

_TEXT = (
    "abject afternoons anywheres appeal appeals astern bather beckon believed believer "
    "believers bidden biddle bitting bottoms bought buildings burned calves camber cambers "
    "canter carrie carrier carries cather censer centare centers centner centra certainty "
    "chamfer chamfers champers chanced chancel chances chancre chancy change chidden chinks "
    "chowed cither clamber clambers coiner coiners conner corder corer corers corker corkers "
    "cornea corneas corned cornel cornels cornet cornets cornier corning coroner coroners "
    "costly coward cowards cropped crying curried dearest diddle dither dolled dripped "
    "drooped dropper drought drying easter easters entice entranced entrances environments "
    "equably esther evenings eventing expert experts explode explorer explores exsect "
    "factually father fiddle fitting frying gainly garget gather haloes halved halvers "
    "harried helves hither hitting hodden homebody howard insider insides kitting lather "
    "lection legion legions lither livelier liveliest lively lobation locate locater locates "
    "locution lolled married massage massages mather meddle midden middles minuet minuets "
    "minuses minuted minuter minutest mither moaning moistly mooning mornings mourning muddle "
    "neatest norther northers objects obtect officer officers onside pandered parget parried "
    "passade passible pastern pearlier piddle pitting placer places placet placid planed "
    "plated played pleased pleases polled possibles potion potions preferable presumable "
    "priorities prioritized prioritizes propped provably prying purely quadrat rasher ratter "
    "realty regally reilly relieve relieves renter ridden riddle rilled roiled roller salves "
    "scored scorner scorners seeping setting shewed shitting shooed shored shoved shower "
    "sifting silting siting sittings sleeping slitting slowed snored snowed someones sorely "
    "souther southerns southers specially spitting spored squally starch stared steeping "
    "stoked stoned stores storey storied stormed stowed suction suctions surety suspects "
    "sweepings sweeting targets tarried tenter things thorough tither tolled toying trolled "
    "trough truing turfed turner vainly valves venter vocation wanderer weeping wester "
    "westerns westers wither withing witting wondered wrought yesterdays zither"
)
REAL_WORDS = frozenset(_TEXT.split())
