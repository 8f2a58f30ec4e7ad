# What the robot can be asked to tell (command-frames "talk" topics) and the phrases people use
# for each: "say the time", "tell what day is tomorrow", "tell something about yourself".
version: 1
categories:
  - name: talk_topic
    synonyms: [topic, conversation topic, talk topics]
  - name: self_introduction
    parents: [talk_topic]
    synonyms: [something about yourself, something about you, about yourself, yourself, who you are,
               what you are, introduce yourself, introduction, your introduction, self introduction,
               a self introduction, tell about yourself]
  - name: time
    parents: [talk_topic]
    plural: time
    synonyms: [the time, what time it is, what time is it, current time, the current time, the time now,
               the hour, what the time is, time of day, the time of day, clock time]
  - name: date_today
    singular: date today
    plural: date today
    parents: [talk_topic]
    synonyms: [what day is today, what day it is today, what day today is, today's date, todays date, the date,
               the date today, date of today, today, what is the date today, what the date is, the current date,
               what day it is, the day today]
  - name: date_tomorrow
    singular: date tomorrow
    plural: date tomorrow
    parents: [talk_topic]
    synonyms: [what day is tomorrow, what day it is tomorrow, what day tomorrow is, tomorrow's date, tomorrows date,
               the date tomorrow, date of tomorrow, tomorrow, what is the date tomorrow, what date is tomorrow,
               the day after today, the day tomorrow]
  - name: team_name
    singular: team name
    plural: team name
    parents: [talk_topic]
    synonyms: [your teams name, your team's name, the teams name, the team's name, the name of your team,
               the name of the team, your team name, what your team is called, the team name, what your team is named]
  - name: team_country
    singular: team country
    plural: team country
    parents: [talk_topic]
    synonyms: [your teams country, your team's country, the teams country, the team's country, the country of your team,
               where your team is from, where your team comes from, which country you come from, which country you are from,
               where you come from, where you are from, your country, your home country, your team country]
  - name: team_affiliation
    singular: team affiliation
    plural: team affiliation
    parents: [talk_topic]
    synonyms: [your teams affiliation, your team's affiliation, the teams affiliation, the team's affiliation,
               the affiliation of your team, your affiliation, your team affiliation, which university your team is from,
               which institution your team belongs to, who your team belongs to, your university, your institution]
  - name: weekday
    parents: [talk_topic]
    synonyms: [the day of the week, day of the week, what day of the week it is, what day of the week is today,
               which day of the week it is, which day of the week, the weekday, today's weekday, the week day, week day]
  - name: day_of_month
    singular: day of month
    plural: day of month
    parents: [talk_topic]
    synonyms: [the day of the month, day of the month, what day of the month it is, which day of the month it is,
               which day of the month, the day of month, the date of the month, what day of the month is today]
