// ESLint's flat config: typescript-eslint's recommended rules and React's hooks rules over the package, the demo,
// the tests and the benches. `npm run lint` runs it after `prettier --check` (formatting is Prettier's, not ESLint's).
import js from '@eslint/js';
import reactHooks from 'eslint-plugin-react-hooks';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    ignores: [
      '**/node_modules/**',
      '**/dist/**',
      'test-results/**',
      'playwright-report/**',
      'tests/fixtures/**',
      '**/static/draco/**',
      '.scratch/**',
    ],
  },
  // A disable comment that no longer disables anything is an error; one without a reason (`-- why`) fails
  // tests/package/lintComments.test.ts.
  { linterOptions: { reportUnusedDisableDirectives: 'error' } },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    files: ['**/*.{ts,tsx,mts,js,mjs,cjs}'],
    languageOptions: {
      globals: { ...globals.browser, ...globals.node },
    },
    plugins: { 'react-hooks': reactHooks },
    rules: {
      'react-hooks/rules-of-hooks': 'error',
      'react-hooks/exhaustive-deps': 'error',
      // A key is left out of an object by destructuring it into a `_name` (`const { mesh: _mesh, ...rest } = props`),
      // and a callback's unused parameter is written `_name` to keep its place: both are meant.
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_', caughtErrorsIgnorePattern: '^_', ignoreRestSiblings: true },
      ],
    },
  },
);
