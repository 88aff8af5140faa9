import { useRef, useState, type ChangeEvent } from 'react';
import { downloadBlob } from '../../panel/downloadBlob';
import type { LabState } from '../state/LabState';
import { encodeLabState } from './share/labLink';
import { starterBindings } from '../state/starters';
import { openedBindings } from './submission/openedBindings';
import { openMessage } from './submission/openMessage';
import { readSubmissionFiles } from './submission/readSubmissionFiles';
import { submissionZip, type SubmissionModelFiles } from './submission/submissionFiles';
import { readZip, type ZipEntry } from './submission/zip';

/** The page's address with the state after `#s=`: a link that opens the lab as it is now. */
export async function shareLinkOf(state: LabState, base: string = location.href): Promise<string> {
  return `${base.replace(/#.*$/, '')}#s=${await encodeLabState(state)}`;
}

/** The files of a pick: a zip's entries, or the picked files under their folder paths. */
async function pickedFiles(files: readonly File[]): Promise<ZipEntry[]> {
  if (files.length === 1 && /\.zip$/i.test(files[0]?.name ?? ''))
    return readZip(new Uint8Array(await (files[0] as File).arrayBuffer()));
  return Promise.all(
    files.map(async (file) => ({
      name: file.webkitRelativePath || file.name,
      bytes: new Uint8Array(await file.arrayBuffer()),
    })),
  );
}

export interface LabHandInProps {
  state: LabState;
  /** The config's file names (default: `<model>.vert.glsl`, `<model>.frag.glsl`). */
  files: SubmissionModelFiles;
  onOpen: (change: Pick<LabState, 'sources' | 'bindings'>) => void;
}

/** Share, download and open: a link with the whole state, the hand-in as a zip the grading CLI reads, and back. */
export function LabHandIn({ state, files, onOpen }: LabHandInProps) {
  const [message, setMessage] = useState<{ text: string; problem: boolean } | null>(null);
  const zipInput = useRef<HTMLInputElement>(null);
  const folderInput = useRef<HTMLInputElement>(null);

  const share = async () => {
    try {
      const link = await shareLinkOf(state);
      history.replaceState(history.state, '', link);
      await navigator.clipboard?.writeText(link).catch(() => undefined);
      setMessage({
        text: `Link copied (also in the address bar): ${link.length} characters; it reproduces this lab exactly.`,
        problem: false,
      });
    } catch (error) {
      setMessage({ text: (error as Error).message, problem: true });
    }
  };
  const download = async () => {
    try {
      const bytes = await submissionZip(state, files);
      downloadBlob(new Blob([bytes as Uint8Array<ArrayBuffer>], { type: 'application/zip' }), 'submission.zip');
      setMessage({ text: 'submission.zip: the files the grader reads, and bindings.json.', problem: false });
    } catch (error) {
      setMessage({ text: (error as Error).message, problem: true });
    }
  };
  const open = async (event: ChangeEvent<HTMLInputElement>) => {
    const picked = Array.from(event.target.files ?? []);
    event.target.value = '';
    if (picked.length === 0) return;
    try {
      const entries = await pickedFiles(picked);
      const contents = readSubmissionFiles(entries, files);
      if (Object.keys(contents.sources).length > 0) {
        // With a config its bindings lie under the hand-in's; without, the convention's names the hand-in uses.
        const defaults = Object.keys(files).length > 0 ? null : starterBindings(state.convention);
        onOpen({
          sources: { ...state.sources, ...contents.sources },
          bindings: openedBindings(contents.bindings, contents.sources, defaults),
        });
      }
      setMessage(openMessage(entries, contents, files));
    } catch (error) {
      setMessage({ text: (error as Error).message, problem: true });
    }
  };

  return (
    <div className="sv-lab-toolbar" role="group" aria-label="Share and hand in">
      <button type="button" onClick={share} data-lab-action="share">
        Copy share link
      </button>
      <button type="button" onClick={download} data-lab-action="download">
        Download submission
      </button>
      <button type="button" onClick={() => zipInput.current?.click()} data-lab-action="open">
        Open submission (zip or files)…
      </button>
      <button type="button" onClick={() => folderInput.current?.click()} data-lab-action="open-folder">
        Open folder…
      </button>
      <input
        ref={zipInput}
        type="file"
        accept=".zip,.glsl,.json,.vert,.frag,.vs,.fs"
        multiple
        hidden
        onChange={open}
        data-lab-input="files"
      />
      <input
        ref={folderInput}
        type="file"
        hidden
        onChange={open}
        data-lab-input="folder"
        {...{ webkitdirectory: '' }}
      />
      {message && (
        <p
          role={message.problem ? 'alert' : 'status'}
          className={message.problem ? 'sv-lab-problem' : undefined}
          data-lab-message=""
          style={{ margin: 0, flexBasis: '100%' }}
        >
          {message.text}
        </p>
      )}
    </div>
  );
}
