format: mllm-search.scenario/1
id: hospital-partial-06
title: The chaplain called to a family in the ICU (incomplete schedule)
environment: hospital
schedule_type: partial
start_time: "14:30"
time_limit_min: 45
robot_start: {region: operating_room}
query: >-
  Find the hospital chaplain Father Michael O'Brien, a man in a black suit with a clerical
  collar and a prayer book, and tell him a second family has asked for a visit.
target:
  name: Father Michael O'Brien
  appearance: {role: chaplain, clothing: black suit with clerical collar, accessories: [prayer book]}
  itinerary:
    - {region: patient_ward, from: "09:00", to: "11:00", activity: morning visits, near: bed}
    - {region: staff_lounge, from: "12:00", to: "12:45", activity: lunch, near: sofa}
    - {region: icu, from: "14:00", to: "15:10", activity: with the family at ICU bed 3, near: bed}
    - {region: main_lobby, from: "15:20", to: "16:30", activity: preparing the evening service, near: chair}
user_schedule:
  - "09:00-11:00 morning visits in the Patient Ward"
  - "17:00-18:00 evening service in the multi-faith corner of the Main Lobby"
database:
  - "ICU 13:40: the family of the patient in bed 3 (end-of-life care) asked for the chaplain; Father O'Brien confirmed he will come at 14:00."
  - "Chaplaincy note: bedside visits with families usually last about an hour."
  - "Chaplain Rev. Sarah Lee: afternoon visits in the Patient Ward 13:30-16:00."
  - "Operating Room: instrument count audit at 16:00."
distractors:
  - name: Rev. Sarah Lee
    appearance: {role: chaplain, clothing: black suit with clerical collar}
    itinerary:
      - {region: patient_ward, from: "13:30", to: "16:00", activity: afternoon visits, near: bed}
  - name: Mr. Liam Byrne
    appearance: {role: visitor, clothing: black suit, accessories: [tissues]}
    itinerary:
      - {region: icu, from: "13:00", to: "16:00", activity: with his father at bed 3, near: curtain}
  - name: Nurse Grace Lin
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: ICU charge nurse, near: monitor}
rationale: >-
  Incomplete schedule: a 6 h gap (11:00-17:00). The 13:40 ICU entry says Father O'Brien comes to
  bed 3 at 14:00 and visits last about an hour, so at 14:30 he is in the ICU. Rev. Sarah Lee is a
  look-alike chaplain without the prayer book, in the Patient Ward of his morning schedule.
