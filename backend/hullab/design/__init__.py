"""Design comparison (seed 002): the criteria rows read from analysis results, the designer's
weighted ranking and how far each weight may move before the winner changes. Pure Python, no
physics of its own: it reads what the analyses computed."""
