;; minirt's language server in Emacs with eglot (built in from Emacs 29;
;; `apt-get install elpa-eglot` on Debian 12's Emacs 28): add to your init file.
(define-derived-mode minirt-mode prog-mode "miniRT"
  "Major mode for minirt .rt scene files."
  (setq-local comment-start "# ")
  (setq-local comment-start-skip "#+[ \t]*"))
(add-to-list 'auto-mode-alist '("\\.rt\\'" . minirt-mode))
(with-eval-after-load 'eglot
  (add-to-list 'eglot-server-programs '(minirt-mode . ("minirt" "lsp"))))
(add-hook 'minirt-mode-hook #'eglot-ensure)
