// What is wrong with an input, in the page's language: the model's problems (codes and values
// beside the English RangeError/TypeError, src/model/inputProblem.ts) for the fields and
// notices of the UI.
export { errorText, problemText, subjectText } from '../model/inputProblem';
