"""Frames to an animated GIF (Pillow) or an MP4 (imageio-ffmpeg, ``pip install 'glfixed[mp4]'``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from glfixed.scene.output_files import atomic_write

MP4_HINT = "--mp4 needs imageio-ffmpeg: pip install 'glfixed[mp4]'"


def check_mp4() -> None:
    """Raise ImportError (saying what to install) when MP4s cannot be written."""
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError as error:
        raise ImportError(MP4_HINT) from error


def _rgb(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))


def write_gif(path: Path, frames: list[Path], fps: float) -> Path:
    """An endlessly looping GIF of the PNG ``frames``."""
    from PIL import Image

    images = [Image.fromarray(_rgb(p)) for p in frames]
    duration = max(20, round(1000.0 / fps))  # browsers slow down GIF frames under 20 ms
    return atomic_write(Path(path), lambda p: images[0].save(
        p, format="GIF", save_all=True, append_images=images[1:], duration=duration, loop=0))


def write_mp4(path: Path, frames: list[Path], fps: float) -> Path:
    """An H.264 MP4 (yuv420p, which players expect) of the PNG ``frames``; odd sizes are
    padded by one pixel of the edge colour, since yuv420p needs even ones."""
    check_mp4()
    import imageio_ffmpeg

    first = _rgb(frames[0])
    height, width = first.shape[:2]
    even = (width + width % 2, height + height % 2)

    def write(temporary: Path) -> None:
        writer = imageio_ffmpeg.write_frames(str(temporary), even, fps=fps, codec="libx264", pix_fmt_out="yuv420p",
                                             macro_block_size=1, output_params=["-f", "mp4"], ffmpeg_log_level="error")
        writer.send(None)
        try:
            for frame in frames:
                rgb = _rgb(frame)
                if rgb.shape[:2] != (height, width):
                    raise ValueError(f"{frame}: every frame of a video has the size of the first ({width}x{height})")
                writer.send(np.ascontiguousarray(np.pad(rgb, ((0, even[1] - height), (0, even[0] - width), (0, 0)),
                                                        mode="edge")))
        finally:
            writer.close()

    return atomic_write(Path(path), write)
