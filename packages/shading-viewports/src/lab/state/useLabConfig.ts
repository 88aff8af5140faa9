import { useEffect, useState } from 'react';
import { loadLabConfig, type LabConfig } from './labConfig';

/** The grading config at a URL, as the lab has it now. */
export interface LabConfigStatus {
  /** The config, once read and checked; null without a URL, while it loads, or when it could not be read. */
  config: LabConfig | null;
  /** Why it could not be read, in a sentence; null otherwise. */
  error: string | null;
  /** A URL is given and neither its config nor its error has come yet: its scenes are not known. */
  pending: boolean;
}

/**
 * Loads the grading config at `url` (again for each new URL); `onError` is told when it cannot be read. Its model
 * modules load from the page's origin or `allowModelOrigins` only.
 */
export function useLabConfig(
  url: string | null,
  onError: (error: Error) => void,
  allowModelOrigins: readonly string[] = [],
): LabConfigStatus {
  // By value: a new array of the same origins loads nothing again.
  const allow = allowModelOrigins.join(' ');
  const [loaded, setLoaded] = useState<{ url: string; config: LabConfig | null; error: string | null } | null>(null);
  useEffect(() => {
    if (!url) return undefined;
    let current = true;
    loadLabConfig(url, undefined, allow ? allow.split(' ') : []).then(
      (config) => {
        if (current) setLoaded({ url, config, error: null });
      },
      (error: Error) => {
        if (!current) return;
        setLoaded({ url, config: null, error: error.message });
        onError(error);
      },
    );
    return () => {
      current = false;
    };
  }, [url, onError, allow]);
  const mine = url && loaded?.url === url ? loaded : null;
  return { config: mine?.config ?? null, error: mine?.error ?? null, pending: url !== null && mine === null };
}
