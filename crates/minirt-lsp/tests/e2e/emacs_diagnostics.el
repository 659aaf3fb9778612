;; Run by test_emacs.py in `emacs --batch` after the set-up of
;; editors/emacs/minirt.el: opens the scene named by $MINIRT_SCENE with the
;; set-up loaded, waits for eglot's diagnostics (flymake), writes them to
;; $MINIRT_EMACS_OUT one a line (line, character offset in the line, type, message), and exits.
(require 'eglot)
(find-file (getenv "MINIRT_SCENE"))
(run-hooks 'post-command-hook)
(defvar minirt-test-buffer (current-buffer))
(defun minirt-test-diagnostics ()
  "The diagnostics eglot holds for the scene: Flymake's, or those kept for it."
  (with-current-buffer minirt-test-buffer
    (or (flymake-diagnostics) (copy-sequence eglot--diagnostics))))
(let ((tries 0))
  (while (and (< tries 200) (null (minirt-test-diagnostics)))
    (setq tries (1+ tries))
    (when (and (bound-and-true-p flymake-mode) (fboundp 'flymake-start)) (flymake-start))
    (accept-process-output nil 0.05)))
(with-temp-file (getenv "MINIRT_EMACS_OUT")
  (dolist (d (sort (minirt-test-diagnostics) (lambda (a b) (< (flymake-diagnostic-beg a) (flymake-diagnostic-beg b)))))
    (let ((beg (flymake-diagnostic-beg d)))
      (insert (format "%d\t%d\t%s\t%s\n"
                      (with-current-buffer (flymake-diagnostic-buffer d) (line-number-at-pos beg))
                      (with-current-buffer (flymake-diagnostic-buffer d) (save-excursion (goto-char beg) (- beg (line-beginning-position))))
                      (flymake-diagnostic-type d)
                      (car (split-string (flymake-diagnostic-text d) "\n")))))))
(kill-emacs 0)
