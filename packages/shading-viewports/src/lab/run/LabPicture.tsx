import type { HTMLAttributes, ReactNode } from 'react';
import type { PictureKind } from '../scene/useLabPointer';

/** The inspector's cursor on a model's pictures: a pixel of canvases of `size`, followed or pinned. */
export interface PictureCursor {
  x: number;
  y: number;
  size: { width: number; height: number };
  pinned: boolean;
}

export interface LabPictureProps {
  kind: PictureKind;
  caption: string;
  /** The picture's accessible name: what it shows and how to use it. */
  name: string;
  /** The picture's CSS size (the scene's). */
  size: { width: number; height: number };
  /** The pointer and key handlers of the picture's surface. */
  surface: HTMLAttributes<HTMLDivElement>;
  cursor: PictureCursor | null;
  children: ReactNode;
  /** Shown under the caption (the heat map's legend). */
  after?: ReactNode;
}

/**
 * One of a model's pictures: its canvases, a focusable surface over them that takes the pointer and the keys, and a
 * marker on the inspected pixel (a ring, solid when pinned).
 */
export function LabPicture({ kind, caption, name, size, surface, cursor, children, after }: LabPictureProps) {
  return (
    <figure className="sv-lab-figure" data-lab-figure={kind}>
      <figcaption>{caption}</figcaption>
      <div className="sv-lab-picture" style={size} data-lab-picture={kind}>
        {children}
        {cursor && (
          <span
            className="sv-lab-marker"
            data-lab-marker={cursor.pinned ? 'pinned' : 'following'}
            aria-hidden="true"
            style={{
              left: `${(100 * (cursor.x + 0.5)) / cursor.size.width}%`,
              top: `${(100 * (cursor.y + 0.5)) / cursor.size.height}%`,
            }}
          />
        )}
        <div className="sv-lab-pointer" {...surface} role="img" aria-label={name} />
      </div>
      {after}
    </figure>
  );
}
