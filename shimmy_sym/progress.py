"""Progress bars for long loops (tqdm), written once."""
from __future__ import annotations

__all__ = ["progress"]


def progress(items, enabled: bool = True, desc: str = ""):
    """``items`` wrapped in a tqdm progress bar when ``enabled`` and there is more than one item.

    The bar goes to stderr and disappears when done (``leave=False``), so piped output stays clean.

    Parameters
    ----------
    items : sequence
        What the loop runs over (a list: its length sizes the bar).
    enabled : bool
        ``False`` returns ``items`` unchanged.
    desc : str
        Label of the bar.
    """
    items = list(items)
    if not enabled or len(items) < 2:
        return items
    from tqdm.auto import tqdm
    return tqdm(items, desc=desc, leave=False)
