import type { GradingResults } from './gradingResults';

/**
 * The teacher's warnings of a run: one for each scene that some model could not judge (its mask kept too few pixels,
 * `notJudged` in the scene's results), naming the models and the pixels compared, and asking for larger pictures.
 * Such a scene costs no student points: a config should not hold one.
 */
export function notJudgedWarnings(results: Pick<GradingResults, 'scenes' | 'submissions'>): string[] {
  return results.scenes.flatMap((scene, i) => {
    const models = new Map<string, { compared: number; width: number; height: number }>();
    for (const submission of results.submissions)
      for (const [model, result] of Object.entries(submission.models)) {
        const at = result.scenes[i];
        if (at?.notJudged && !models.has(model))
          models.set(model, { compared: at.compared, width: at.width, height: at.height });
      }
    if (models.size === 0) return [];
    const counts = [...models].map(
      ([model, { compared, width, height }]) => `${model} ${compared} of ${width * height} pixels`,
    );
    return [
      `warning: scene "${scene.name}" (${scene.width} × ${scene.height}) is not judged for ${[...models.keys()].join(', ')}: too few pixels can be compared with the reference (${counts.join(', ')}), so it cannot tell a right shader from a wrong one and costs no points. Give this scene larger pictures in the config (its width and height, or its zoom).`,
    ];
  });
}
