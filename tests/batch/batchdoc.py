"""The examples of docs/BATCH.md as the cluster tests read them: the fenced block that follows a
given sentence, verbatim, so that a test runs what a reader copies and the page cannot drift
from what was tested."""
import re


class DocError(Exception):
    pass


def fenced_block(path, after, language):
    """The text of the first ```language block after the line that contains `after`."""
    with open(path, encoding='utf-8') as f:
        text = f.read()
    at = text.find(after)
    if at < 0:
        raise DocError(f'{path}: no line with "{after}" (the sentence that introduces the example)')
    fence = re.compile(r'^```' + re.escape(language) + r'[ \t]*\n(.*?)^```[ \t]*$', re.M | re.S)
    match = fence.search(text, at)
    if not match:
        raise DocError(f'{path}: no ```{language} block after "{after}"')
    between = text[at:match.start()]
    if '```' in between:
        raise DocError(f'{path}: the first block after "{after}" is not ```{language}')
    return match.group(1)
