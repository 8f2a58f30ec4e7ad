# People and what the robot can tell about them: gestures, poses and garments. A command names a
# person by any of these ("the person raising their left arm", "a seated person", "the person
# wearing a white coat"); the synonyms are the phrases people use, so that reworded commands
# are understood too. Enumerate a vocabulary with descendants(find("gesture")) and so on.
version: 1
categories:
  - name: person
    plural: people
    synonyms: [human, human being, individual, persons, somebody, someone, guest, visitor]
    properties:
      graspable: false
      can_talk: true

  # Gestures (command-frames values)
  - name: gesture
    synonyms: [hand gesture, body gesture]
  - name: waving
    parents: [gesture]
    plural: waving
    synonyms: [waves, waving person, person waving, waving people, waving their hand, waving his hand,
               waving her hand, waving a hand, waving their hands, waving at you, waving hand, hand waving,
               who is waving, that is waving, wave]
  - name: raising_left_arm
    singular: raising left arm
    plural: raising left arm
    parents: [gesture]
    synonyms: [raising their left arm, raising the left arm, raising his left arm, raising her left arm,
               raises their left arm, raises the left arm, with the left arm up, with their left arm up,
               with the left arm raised, with their left arm raised, left arm raised, left arm up,
               raising their left hand, raising the left hand, raising left hand, left hand raised, left hand up,
               with the left hand up, with their left hand up, holding up their left arm, lifting their left arm,
               lifting the left arm]
  - name: raising_right_arm
    singular: raising right arm
    plural: raising right arm
    parents: [gesture]
    synonyms: [raising their right arm, raising the right arm, raising his right arm, raising her right arm,
               raises their right arm, raises the right arm, with the right arm up, with their right arm up,
               with the right arm raised, with their right arm raised, right arm raised, right arm up,
               raising their right hand, raising the right hand, raising right hand, right hand raised, right hand up,
               with the right hand up, with their right hand up, holding up their right arm, lifting their right arm,
               lifting the right arm]
  - name: pointing_left
    singular: pointing left
    plural: pointing left
    parents: [gesture]
    synonyms: [pointing to the left, pointing at the left, pointing towards the left, pointing toward the left,
               pointing to their left, pointing to his left, pointing to her left, pointing leftwards, pointing left,
               points to the left, points left, pointing to the left side, pointing on the left]
  - name: pointing_right
    singular: pointing right
    plural: pointing right
    parents: [gesture]
    synonyms: [pointing to the right, pointing at the right, pointing towards the right, pointing toward the right,
               pointing to their right, pointing to his right, pointing to her right, pointing rightwards,
               pointing right, points to the right, points right, pointing to the right side, pointing on the right]

  # Poses (command-frames values)
  - name: pose
    synonyms: [posture, body pose, body posture]
  - name: sitting
    parents: [pose]
    plural: sitting
    synonyms: [seated, sitting down, sits, sitting person, sitting people, person sitting, who is sitting,
               that is sitting, sat, sitting on a chair, taking a seat]
  - name: standing
    parents: [pose]
    plural: standing
    synonyms: [standing up, stands, standing person, standing people, person standing, who is standing,
               that is standing, upright, on their feet, stood]
  - name: lying
    parents: [pose]
    plural: lying
    synonyms: [lying down, lying person, lying people, person lying, who is lying, that is lying, lies,
               laying, laying down, lying on the floor, reclining]

  # Garments (command-frames values); people say them in the singular and the plural
  - name: garment
    synonyms: [clothing, clothes, piece of clothing, item of clothing, apparel, outfit]
    properties:
      worn_by_people: true
  - name: t_shirt
    singular: t shirt
    plural: t shirts
    parents: [garment]
    synonyms: [tshirt, tshirts, tee shirt, tee shirts, tee, tees]
  - name: shirt
    parents: [garment]
    synonyms: [dress shirt, button down shirt, polo shirt, polo]
  - name: blouse
    parents: [garment]
    synonyms: [ladies shirt]
  - name: sweater
    parents: [garment]
    synonyms: [jumper, jumpers, pullover, pullovers, sweatshirt, sweatshirts, jersey, cardigan, hoodie, hoodies]
  - name: coat
    parents: [garment]
    synonyms: [overcoat, overcoats, raincoat, raincoats, trench coat, parka]
  - name: jacket
    parents: [garment]
    synonyms: [blazer, blazers, windbreaker, anorak, bomber jacket]
  - name: dress
    parents: [garment]
    synonyms: [gown]
  - name: skirt
    parents: [garment]
  - name: trousers
    singular: trousers
    plural: trousers
    parents: [garment]
    synonyms: [pants, jeans, slacks, pair of trousers, pair of pants]
  - name: shorts
    singular: shorts
    plural: shorts
    parents: [garment]
  - name: hat
    parents: [garment]
    synonyms: [cap, caps, beanie, headwear]
  - name: scarf
    parents: [garment]
