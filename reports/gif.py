"""Animated images that open offline: matplotlib frames to a looping GIF, byte for byte reproducible.

No equation of the paper is implemented here.  A scene (:class:`Scene`) is one
:class:`matplotlib.figure.Figure` whose artists are moved by ``update(j)`` for frame ``j``;
:func:`render` draws each frame with the Agg backend (no pyplot, no display) and
:func:`encode_gif` writes them with Pillow: one palette for all frames (median cut over a
few sampled frames, no dithering), each frame then mapped onto it, a fixed frame
duration and endless loop.  Neither step reads a clock or a random source, so the same
scene gives the same bytes on every run; GIF carries no date.  A GIF shows in every
browser and in Jupyter without JavaScript, which an animated SVG or an HTML player would
need (or need a browser that runs SMIL).
"""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.artist import Artist
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

#: Colours of the shared palette (a GIF holds at most 256).
PALETTE_COLOURS = 64
#: Frames sampled to build the palette (evenly over the animation).
PALETTE_SAMPLES = 6


@dataclass
class Scene:
    """A figure and the function that poses its artists for frame ``j`` (``0 <= j < frames``).

    ``moving`` lists the artists ``update`` changes: the rest of the figure is drawn once
    and each frame redraws only them on a copy of it (:func:`render`).
    """

    figure: Figure
    update: Callable[[int], None]
    frames: int
    moving: Sequence[Artist] = ()


@dataclass(frozen=True)
class Animation:
    """An animated GIF with what it shows.

    Attributes
    ----------
    data : bytes
        The GIF file (loops forever).
    frames : int
        Number of frames.
    duration_ms : int
        Display time of each frame in milliseconds.
    width, height : int
        Size in pixels.
    magnification : float
        Factor by which displacements and rotations are drawn larger than computed.
    caption : str
        What the animation shows, including the magnification (plain text).
    """

    data: bytes
    frames: int
    duration_ms: int
    width: int
    height: int
    magnification: float
    caption: str

    def data_uri(self) -> str:
        """Return the GIF as a data URI, for the ``src`` of an HTML ``<img>``.

        Returns
        -------
        str
            ``data:image/gif;base64,...``.
        """
        return "data:image/gif;base64," + base64.b64encode(self.data).decode("ascii")

    def save(self, path: str | Path) -> Path:
        """Write the GIF to ``path``.

        Parameters
        ----------
        path : str or Path
            The file to write (``.gif``).

        Returns
        -------
        Path
            The path written.
        """
        target = Path(path)
        target.write_bytes(self.data)
        return target

    def _repr_html_(self) -> str:
        """Return the GIF as an ``<img>`` with its caption (Jupyter)."""
        text = html.escape(self.caption)
        return (
            f'<figure><img src="{self.data_uri()}" width="{self.width}" '
            f'height="{self.height}" alt="{text}"><figcaption>{text}</figcaption></figure>'
        )


def render(scene: Scene) -> list[Image.Image]:
    """Draw every frame of ``scene`` with Agg and return them as RGB images.

    The figure without its moving artists is drawn once; each frame restores that
    background and draws the moving artists over it (matplotlib's blitting).
    """
    fig = scene.figure
    canvas = FigureCanvasAgg(fig)
    for artist in scene.moving:
        artist.set_animated(True)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    images = []
    for j in range(scene.frames):
        scene.update(j)
        canvas.restore_region(background)
        for artist in scene.moving:
            fig.draw_artist(artist)
        rgba = np.asarray(canvas.buffer_rgba())
        images.append(Image.fromarray(rgba[..., :3].copy(), "RGB"))
    return images


def encode_gif(images: list[Image.Image], duration_ms: int) -> bytes:
    """Return ``images`` as one looping GIF on a shared palette (deterministic bytes).

    Parameters
    ----------
    images : list of PIL.Image.Image
        RGB frames of one size.
    duration_ms : int
        Display time of each frame.
    """
    if not images:
        raise ValueError("an animation needs at least one frame")
    picks = sorted({round(i) for i in np.linspace(0, len(images) - 1, PALETTE_SAMPLES)})
    width, height = images[0].size
    strip = Image.new("RGB", (width, height * len(picks)), "white")
    for k, i in enumerate(picks):
        strip.paste(images[i], (0, k * height))
    palette = strip.quantize(PALETTE_COLOURS, method=Image.Quantize.MEDIANCUT)
    frames = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    out = io.BytesIO()
    frames[0].save(
        out,
        format="GIF",
        save_all=True,
        append_images=frames[1:],
        duration=duration_ms,
        loop=0,
        optimize=False,
    )
    return out.getvalue()


def animation(scene: Scene, duration_ms: int, magnification: float, caption: str) -> Animation:
    """Render ``scene`` and return it as an :class:`Animation` (the figure is left as it is)."""
    images = render(scene)
    width, height = images[0].size
    return Animation(
        data=encode_gif(images, duration_ms),
        frames=len(images),
        duration_ms=duration_ms,
        width=width,
        height=height,
        magnification=magnification,
        caption=caption,
    )
