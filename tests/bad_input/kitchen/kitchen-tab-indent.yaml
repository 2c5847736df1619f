- label: egg
	states: [raw]
