a:
  pick_by_next_word: vowel
