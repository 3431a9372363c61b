"""Writing an animated GIF from RGB frames with Pillow, on one fixed palette.

Quantizing each frame to its own palette (median cut, octree) costs several
milliseconds a frame; mapping it to a palette chosen once costs a tenth of
that, and every frame shares the file's global colour table.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any, Self

__all__ = ["GifWriter", "blends"]


def blends(
    colours: Sequence[str], unders: Sequence[str], alphas: Sequence[float] = (0.35, 0.65, 1.0)
) -> list[tuple[int, int, int]]:
    """Each colour over each of ``unders`` at each alpha, as RGB bytes: the
    shades an antialiased edge of that colour takes."""
    from matplotlib.colors import to_rgb

    out: list[tuple[int, int, int]] = []
    for c in colours:
        rc = to_rgb(c)
        for u in unders:
            ru = to_rgb(u)
            for a in alphas:
                rgb = tuple(round(255 * (a * x + (1 - a) * y)) for x, y in zip(rc, ru, strict=True))
                if rgb not in out:
                    out.append(rgb)  # type: ignore[arg-type]
    return out


class GifWriter:
    """``with GifWriter(path, fps, palette) as gif: gif.add(image)`` for
    each frame (a Pillow RGB image); the file is written on leaving the
    block. ``palette``: the 1 to 256 RGB colours every frame is mapped to
    (the nearest, no dithering)."""

    def __init__(
        self, path: str | os.PathLike[str], fps: float, palette: Sequence[tuple[int, int, int]]
    ) -> None:
        from PIL import Image

        colours = list(dict.fromkeys(tuple(int(v) for v in c) for c in palette))
        if not 1 <= len(colours) <= 256:
            raise ValueError(f"a GIF palette has 1 to 256 colours (got {len(colours)})")
        self.path = os.fspath(path)
        self.duration = round(1000 / fps)
        self.images: list[Any] = []
        flat = [v for c in colours for v in c]
        self._palette = Image.new("P", (1, 1))
        self._palette.putpalette(flat + flat[-3:] * (256 - len(colours)))

    def add(self, image: Any) -> None:
        from PIL import Image

        self.images.append(image.quantize(palette=self._palette, dither=Image.Dither.NONE))

    def __enter__(self) -> Self:
        return self

    def __exit__(self, kind: type[BaseException] | None, *_: object) -> None:
        if kind is None and self.images:
            first, *rest = self.images
            first.save(
                self.path,
                save_all=True,
                append_images=rest,
                duration=self.duration,
                loop=0,
                optimize=False,
            )
